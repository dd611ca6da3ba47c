#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The bash completion (share/bash-completion/glidetrack) against the command it completes:
#   1. `glidetrack <TAB>` offers every command of `glidetrack --help`, and nothing else;
#   2. `glidetrack CMD --<TAB>` offers every option of `glidetrack CMD --help`, for every CMD;
#   3. values: an option's fixed set (plot --format: png, pdf, svg), directories for --out,
#      files for a positional argument; none for a flag's next word but the arguments.
#
#   bash tests/install/completion.sh GLIDETRACK COMPLETION_FILE
set -euo pipefail
exe="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
completion="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/glidetrack_completion.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The command as a user has it: `glidetrack` on PATH.
mkdir -p "$work/bin" "$work/cwd/out_dir"
ln -s "$exe" "$work/bin/glidetrack"
touch "$work/cwd/study.yaml"
export PATH="$work/bin:$PATH"
cd "$work/cwd"
# shellcheck disable=SC1090
source "$completion"
complete -p glidetrack | grep -q -- "-F _glidetrack glidetrack" || fail "no completion registered for glidetrack"
# offered WORD...: what completing the last WORD offers, one per line, sorted.
offered() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _glidetrack
  printf '%s\n' "${COMPREPLY[@]}" | sed '/^$/d' | sort -u
}
section() {  # the lines of a --help section; reads to the end, so the writer never gets SIGPIPE
  awk -v s="$1" 'done { next } $0 == s { on = 1; next } on && $0 == "" { done = 1; next } on { print }'
}

# 1. Commands.
glidetrack --help | section "Subcommands:" | awk '/^  [a-z]/ { print $1 }' | sort -u >"$work/commands"
[ "$(wc -l <"$work/commands")" -ge 10 ] || fail "glidetrack --help lists $(wc -l <"$work/commands") commands"
offered glidetrack "" >"$work/offered"
diff "$work/commands" "$work/offered" || fail "glidetrack <TAB> does not offer exactly the commands of --help"
offered glidetrack path- | grep -qx path-benchmark || fail "glidetrack path-<TAB> does not offer path-benchmark"

# 2. Options of every command.
options=0
while read -r cmd; do
  glidetrack "$cmd" --help | section "Options:" | grep -o -- '^  -[^ ]*' | tr -d ' ' | tr ',' '\n' | sort -u >"$work/want"
  grep -qx -- --help "$work/want" || fail "no options parsed from glidetrack $cmd --help"
  offered glidetrack "$cmd" - >"$work/got"
  missing="$(comm -23 "$work/want" "$work/got")"
  [ -z "$missing" ] || fail "glidetrack $cmd -<TAB> does not offer: $(echo $missing)"
  options=$((options + $(wc -l <"$work/want")))
done <"$work/commands"
offered glidetrack --q | grep -q . && fail "glidetrack --q<TAB> offers a command option before the command"
offered glidetrack - | grep -qx -- --version || fail "glidetrack -<TAB> does not offer --version"

# 3. Values and arguments.
[ "$(offered glidetrack plot --format "" | tr '\n' ' ')" = "pdf png svg " ] || fail "plot --format <TAB> does not offer png, pdf, svg"
[ "$(offered glidetrack study --out o)" = out_dir ] || fail "study --out o<TAB> does not offer the directory out_dir"
[ "$(offered glidetrack study --out s)" = "" ] || fail "study --out s<TAB> offers a file for a directory"
[ "$(offered glidetrack study s)" = study.yaml ] || fail "study s<TAB> does not offer the file study.yaml"
[ "$(offered glidetrack study --no-plots s)" = study.yaml ] || fail "study --no-plots s<TAB>: a flag takes no value"
echo "ok: the completion offers the $(wc -l <"$work/commands") commands and their $options options of glidetrack --help"
