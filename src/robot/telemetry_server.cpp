// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/robot/telemetry_server.h"

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "glidetrack/io/json.h"
#include "glidetrack/io/message_sink.h"
#include "glidetrack/loop/log_mcap.h"
#include "glidetrack/robot/failsafe.h"
#include "glidetrack/version.h"
#include "telemetry_page.inc"  // kTelemetryAssets: the built-in page (generated from web/)

namespace glidetrack {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

namespace {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::size_t kMaxColumns = 256;
constexpr std::size_t kEventSlots = 64;
constexpr std::size_t kEventBytes = 480;
constexpr std::size_t kEventHistory = 64;  // events a client that subscribes late is sent

// One producer (the control thread), one consumer (the server thread); push and pop neither
// block nor allocate. A full ring refuses the push.
class RowRing {
 public:
  explicit RowRing(std::size_t rows) : data_(rows * kMaxColumns), n_(rows, 0), capacity_(rows) {}
  bool push(const double* v, std::size_t n) {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) >= capacity_) return false;
    const std::size_t slot = h % capacity_;
    std::memcpy(&data_[slot * kMaxColumns], v, n * sizeof(double));
    n_[slot] = n;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  // The oldest row, or nullptr; release() frees it.
  const double* front(std::size_t& n) const {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return nullptr;
    n = n_[t % capacity_];
    return &data_[(t % capacity_) * kMaxColumns];
  }
  void release() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::vector<double> data_;
  std::vector<std::size_t> n_;
  std::size_t capacity_;
  std::atomic<std::size_t> head_{0}, tail_{0};
};

struct EventSlot {
  double t = 0.0;
  std::size_t length = 0;
  char text[kEventBytes] = {};
};

class EventRing {
 public:
  bool push(double t, const std::string& text) {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) >= kEventSlots) return false;
    EventSlot& s = slots_[h % kEventSlots];
    s.t = t;
    s.length = std::min(text.size(), kEventBytes);
    std::memcpy(s.text, text.data(), s.length);
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  const EventSlot* front() const {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    return t == head_.load(std::memory_order_acquire) ? nullptr : &slots_[t % kEventSlots];
  }
  void release() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

 private:
  std::array<EventSlot, kEventSlots> slots_;
  std::atomic<std::size_t> head_{0}, tail_{0};
};

std::uint64_t epoch_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

std::uint64_t stamp(std::uint64_t epoch0, double t) {
  if (!(std::isfinite(t) && t >= 0.0)) return epoch0;
  return epoch0 + static_cast<std::uint64_t>(std::llround(t * 1e9));
}

void put_le(std::string& s, std::size_t at, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) s[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xffu);
}

// The actuator limits as JSON, for serverInfo's metadata: {"m0": {"min", "max", "rate"}, ...}.
std::string limits_json(const ActuatorLimits& l) {
  std::string s = "{";
  auto add = [&](const char* name, const ChannelLimits& c) {
    if (!c.used) return;
    if (s.size() > 1) s += ',';
    s += json_string(name) + R"(:{"min":)" + json_number(c.min) + R"(,"max":)" + json_number(c.max) +
         R"(,"rate":)" + json_number(c.rate) + "}";
  };
  add("m0", l.m0);
  add("rp1", l.rp1);
  add("delta", l.delta);
  add("gamma", l.gamma);
  return s + "}";
}

}  // namespace

void validate(const TelemetrySettings& s) {
  if (s.port < 0 || s.port > 65535) throw std::invalid_argument("telemetry: port must be in [0, 65535]");
  if (s.max_clients < 1) throw std::invalid_argument("telemetry: max_clients must be >= 1");
  if (s.ring_rows < 2) throw std::invalid_argument("telemetry: ring_rows must be >= 2");
  if (s.queue_bytes < 1024) throw std::invalid_argument("telemetry: queue_bytes must be >= 1024");
  if (!(std::isfinite(s.poll_period) && s.poll_period > 0.0 && s.poll_period <= 1.0))
    throw std::invalid_argument("telemetry: poll_period must be in (0, 1] s");
  if (!(std::isfinite(s.linger) && s.linger >= 0.0 && s.linger <= 60.0))
    throw std::invalid_argument("telemetry: linger must be in [0, 60] s");
}

class TelemetryServer::Impl {
 public:
  class WsSession;
  class HttpSession;

  // A channel as advertised: the live side of the channels loop/log_mcap.h makes of a log.
  struct Channel {
    std::string topic, encoding, schema_name, schema_encoding, schema;
  };
  // The channels and messages of LogMcap and McapEvents, to the clients (the server thread).
  class ClientSink : public MessageSink {
   public:
    explicit ClientSink(Impl& server) : server_(server) {}
    std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data) override {
      schemas_.push_back({std::string(name), std::string(encoding), std::string(data)});
      return static_cast<std::uint16_t>(schemas_.size());
    }
    std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                              const McapKeyValues&) override {
      Channel c;
      c.topic = topic;
      c.encoding = message_encoding;
      if (schema_id > 0 && schema_id <= schemas_.size()) {
        const Schema& s = schemas_[schema_id - 1u];
        c.schema_name = s.name;
        c.schema_encoding = s.encoding;
        c.schema = s.data;
      }
      channels_.push_back(std::move(c));
      return static_cast<std::uint16_t>(channels_.size());
    }
    void write_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t,
                       std::string_view data) override {
      server_.publish(channel_id - 1u, log_time, data);
    }
    const std::vector<Channel>& channels() const { return channels_; }

   private:
    struct Schema {
      std::string name, encoding, data;
    };
    Impl& server_;
    std::vector<Schema> schemas_;
    std::vector<Channel> channels_;
  };

  Impl(const TelemetrySettings& s, const ActuatorLimits& limits)
      : settings_(s), limits_json_(limits_json(limits)), rows_(s.ring_rows), row_buffer_(kMaxColumns) {
    boost::system::error_code ec;
    const net::ip::address address = net::ip::make_address(s.bind, ec);
    if (ec) throw std::runtime_error("telemetry: '" + s.bind + "' is not an IP address");
    const tcp::endpoint endpoint(address, static_cast<unsigned short>(s.port));
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(net::socket_base::max_listen_connections, ec);
    if (ec)
      throw std::runtime_error("telemetry: cannot listen on " + s.bind + ":" + std::to_string(s.port) + " (" +
                               ec.message() + ")");
    port_ = acceptor_.local_endpoint().port();
    session_id_ = std::to_string(epoch_ns() / 1000000u);
    accept();
    poll();
    thread_ = std::thread([this] { ioc_.run(); });
  }

  ~Impl() { stop(); }

  void stop() {
    if (!thread_.joinable()) return;
    net::post(ioc_, [this] { shut_down(); });
    thread_.join();
  }

  // The control thread.
  void begin(const std::vector<std::string>& columns) {
    {
      std::lock_guard<std::mutex> lock(columns_mutex_);
      columns_ = columns;
    }
    epoch0_.store(epoch_ns(), std::memory_order_relaxed);
    columns_ready_.store(true, std::memory_order_release);
  }
  void row(const double* v, std::size_t n) {
    if (n > kMaxColumns || !rows_.push(v, n)) ring_drops_.fetch_add(1, std::memory_order_relaxed);
  }
  void event(double t, const std::string& text) {
    if (!events_.push(t, text)) ring_drops_.fetch_add(1, std::memory_order_relaxed);
  }

  int port() const { return port_; }
  std::uint64_t dropped() const { return dropped_.load(); }
  std::uint64_t ring_drops() const { return ring_drops_.load(); }
  std::uint64_t sessions() const { return sessions_total_.load(); }
  int clients() const { return clients_.load(); }

  // The server thread from here on.
  void accept();
  void poll();
  void drain();
  void publish(std::size_t channel, std::uint64_t stamp_ns, std::string_view payload);
  void shut_down();
  void linger(std::chrono::steady_clock::time_point until);
  void add(WsSession* s);
  void remove(WsSession* s);
  bool full() const { return static_cast<int>(ws_.size()) >= settings_.max_clients; }
  std::string server_info() const;
  std::string advertise() const;
  // The channels once the run has begun (else nullptr), and the index of the events channel.
  const std::vector<Channel>* channels() const { return sink_ ? &sink_->channels() : nullptr; }
  std::size_t events_channel() const { return events_index_; }
  const TelemetrySettings& settings() const { return settings_; }
  void count_drop() { dropped_.fetch_add(1, std::memory_order_relaxed); }
  bool stopping() const { return stopping_; }
  const std::deque<std::pair<std::uint64_t, std::string>>& event_history() const { return event_history_; }

 private:
  TelemetrySettings settings_;
  std::string limits_json_;
  net::io_context ioc_{1};
  tcp::acceptor acceptor_{ioc_};
  net::steady_timer timer_{ioc_};
  std::thread thread_;
  int port_ = 0;
  std::string session_id_;
  RowRing rows_;
  EventRing events_;
  std::mutex columns_mutex_;
  std::vector<std::string> columns_;
  std::atomic<bool> columns_ready_{false};
  std::atomic<std::uint64_t> epoch0_{0};
  std::atomic<std::uint64_t> dropped_{0}, ring_drops_{0}, sessions_total_{0};
  std::atomic<int> clients_{0};
  std::unique_ptr<ClientSink> sink_;
  std::unique_ptr<LogMcap> log_;
  std::unique_ptr<McapEvents> events_out_;
  std::size_t events_index_ = 0;
  std::size_t columns_n_ = 0;
  long t_unix_column_ = -1;
  bool started_ = false;  // the first row has been drained
  std::vector<double> row_buffer_;
  std::set<WsSession*> ws_;
  std::deque<std::pair<std::uint64_t, std::string>> event_history_;  // the last kEventHistory events
  bool stopping_ = false;
};

// A WebSocket client: the Foxglove protocol's server side.
class TelemetryServer::Impl::WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(Impl& server, tcp::socket socket) : server_(server), ws_(std::move(socket)) {}

  void start(http::request<http::string_body> request) {
    request_ = std::move(request);
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
      res.set(http::field::sec_websocket_protocol, kSubprotocol);
      res.set(http::field::server, "glidetrack " GLIDETRACK_VERSION_STRING);
    }));
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  // Sends the data of channel `channel` (an index of channels()) if subscribed.
  void send_data(std::size_t channel, std::uint64_t stamp_ns, std::string_view payload) {
    if (channel >= subscription_.size() || subscription_[channel] < 0) return;
    std::string frame(13 + payload.size(), '\0');
    frame[0] = 0x01;
    put_le(frame, 1, static_cast<std::uint64_t>(subscription_[channel]), 4);
    put_le(frame, 5, stamp_ns, 8);
    std::memcpy(&frame[13], payload.data(), payload.size());
    queue(std::move(frame), true);
  }
  void send_text(std::string text) { queue(std::move(text), false); }
  void advertised(std::size_t channels) { subscription_.assign(channels, -1); }
  bool idle() const { return queue_.empty(); }
  void close() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec || server_.stopping()) return;
    server_.add(this);
    registered_ = true;
    send_text(server_.server_info());
    if (server_.channels()) {
      advertised(server_.channels()->size());
      send_text(server_.advertise());
    }
    read();
  }
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }
  void on_read(beast::error_code ec) {
    if (ec) return finish();
    if (ws_.got_text()) handle(beast::buffers_to_string(in_.data()));
    in_.consume(in_.size());
    read();
  }
  void handle(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("op") || !j["op"].is_string()) return status(2, "expected a JSON object with an op");
    const std::string op = j["op"];
    if (op == "subscribe" && j.contains("subscriptions") && j["subscriptions"].is_array()) {
      for (const auto& s : j["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s.contains("channelId") || !s["id"].is_number_unsigned() ||
            !s["channelId"].is_number_unsigned())
          return status(2, "subscribe: expected subscriptions of {id, channelId}");
        const std::uint64_t id = s["id"], channel = s["channelId"];
        if (channel < 1 || channel > subscription_.size() || id > 0xffffffffu) {
          status(1, "subscribe: no channel " + std::to_string(channel));
          continue;
        }
        subscription_[channel - 1] = static_cast<long long>(id);
        // A late client sees the run's events so far.
        if (server_.channels() && channel - 1 == server_.events_channel())
          for (const auto& [ns, payload] : server_.event_history()) send_data(channel - 1, ns, payload);
      }
      return;
    }
    if (op == "unsubscribe" && j.contains("subscriptionIds") && j["subscriptionIds"].is_array()) {
      for (const auto& id : j["subscriptionIds"]) {
        if (!id.is_number_unsigned()) continue;
        for (long long& s : subscription_)
          if (s == id.get<long long>()) s = -1;
      }
      return;
    }
    status(1, "unsupported op '" + op + "': this server only publishes");
  }
  void status(int level, const std::string& message) {
    send_text(R"({"op":"status","level":)" + std::to_string(level) + R"(,"message":)" + json_string(message) + "}");
  }
  void queue(std::string data, bool binary) {
    if (queued_bytes_ + data.size() > server_.settings().queue_bytes) {
      server_.count_drop();
      return;
    }
    queued_bytes_ += data.size();
    queue_.push_back({std::move(data), binary});
    if (!writing_) write();
  }
  void write() {
    writing_ = true;
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(queue_.front().data),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }
  void on_write(beast::error_code ec) {
    writing_ = false;
    if (ec) return finish();
    queued_bytes_ -= queue_.front().data.size();
    queue_.pop_front();
    if (!queue_.empty()) write();
  }
  void finish() {
    if (registered_) server_.remove(this);
    registered_ = false;
    queue_.clear();
    queued_bytes_ = 0;
  }

  struct Frame {
    std::string data;
    bool binary;
  };
  Impl& server_;
  websocket::stream<beast::tcp_stream> ws_;
  http::request<http::string_body> request_;  // the upgrade request, kept for async_accept
  beast::flat_buffer in_;
  std::deque<Frame> queue_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false, registered_ = false;
  std::vector<long long> subscription_;  // per channel index: the client's subscription id, or -1
};

// An HTTP request: the built-in page, or the upgrade to a WebSocket session.
class TelemetryServer::Impl::HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Impl& server, tcp::socket socket) : server_(server), stream_(std::move(socket)) {}
  void start() {
    stream_.expires_after(std::chrono::seconds(10));
    http::async_read(stream_, buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec) return;
    if (websocket::is_upgrade(request_)) {
      const std::string offered(request_[http::field::sec_websocket_protocol]);
      if (offered.find(kSubprotocol) == std::string::npos)
        return respond(http::status::bad_request, "text/plain", "expected the subprotocol foxglove.websocket.v1\n");
      if (server_.full()) return respond(http::status::service_unavailable, "text/plain", "too many clients\n");
      stream_.expires_never();
      std::make_shared<WsSession>(server_, stream_.release_socket())->start(std::move(request_));
      return;
    }
    if (request_.method() != http::verb::get && request_.method() != http::verb::head)
      return respond(http::status::method_not_allowed, "text/plain", "GET only\n");
    std::string target(request_.target());
    if (const std::size_t q = target.find('?'); q != std::string::npos) target.resize(q);
    if (target == "/") target = "/index.html";
    for (const TelemetryAsset& a : kTelemetryAssets)
      if (target == a.path)
        return respond(http::status::ok, a.type, std::string(reinterpret_cast<const char*>(a.data), a.size));
    respond(http::status::not_found, "text/plain", "not found\n");
  }
  void respond(http::status status, const char* type, std::string body) {
    auto res = std::make_shared<http::response<http::string_body>>(status, request_.version());
    res->set(http::field::server, "glidetrack " GLIDETRACK_VERSION_STRING);
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(false);
    const bool head = request_.method() == http::verb::head;
    res->body() = std::move(body);
    res->prepare_payload();
    if (head) res->body().clear();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ec;
      self->stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    });
  }

  Impl& server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

void TelemetryServer::Impl::accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (stopping_) return;
    if (!ec) std::make_shared<HttpSession>(*this, std::move(socket))->start();
    accept();
  });
}

void TelemetryServer::Impl::poll() {
  timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(settings_.poll_period)));
  timer_.async_wait([this](beast::error_code ec) {
    if (ec || stopping_) return;
    drain();
    poll();
  });
}

void TelemetryServer::Impl::drain() {
  if (!sink_ && columns_ready_.load(std::memory_order_acquire)) {
    std::lock_guard<std::mutex> lock(columns_mutex_);
    sink_ = std::make_unique<ClientSink>(*this);
    LogMcapSettings ls;
    ls.prefix = settings_.topic_prefix;
    ls.state_is_estimate = settings_.state_is_estimate;
    ls.failsafe_names = failsafe_reason_names();
    log_ = std::make_unique<LogMcap>(*sink_, columns_, ls);
    events_out_ = std::make_unique<McapEvents>(*sink_, settings_.topic_prefix);
    events_index_ = sink_->channels().size() - 1;
    columns_n_ = columns_.size();
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (columns_[i] == "t_unix") t_unix_column_ = static_cast<long>(i);
    const std::string text = advertise();
    for (WsSession* s : ws_) {
      s->advertised(sink_->channels().size());
      s->send_text(text);
    }
  }
  if (!sink_) return;
  std::size_t n = 0;
  while (const double* row = rows_.front(n)) {
    // Copy out first: the ring slot is free for the control thread once released.
    std::memcpy(row_buffer_.data(), row, n * sizeof(double));
    rows_.release();
    if (n != columns_n_) continue;
    // The first column of every log is t (loop/log_layout.h). A log with the Unix time of its
    // rows (the runtime's t_unix) sets the start from its first row, as export and the MCAP
    // recorder do: mission start + t.
    if (!started_ && t_unix_column_ >= 0) {
      const double start = row_buffer_[static_cast<std::size_t>(t_unix_column_)] - row_buffer_[0];
      if (std::isfinite(start) && start > 0.0) epoch0_.store(stamp(0, start), std::memory_order_relaxed);
    }
    started_ = true;
    if (ws_.empty()) continue;
    log_->write_row(row_buffer_.data(), n, stamp(epoch0_.load(std::memory_order_relaxed), row_buffer_[0]));
  }
  while (const EventSlot* e = events_.front()) {
    const std::string text(e->text, e->length);
    const double t = e->t;
    events_.release();
    const McapLogLevel level = text.rfind("failsafe", 0) == 0 ? McapLogLevel::kError : McapLogLevel::kInfo;
    events_out_->write(stamp(epoch0_.load(std::memory_order_relaxed), t), level, text, settings_.name, "", 0);
  }
}

void TelemetryServer::Impl::publish(std::size_t channel, std::uint64_t stamp_ns, std::string_view payload) {
  for (WsSession* s : ws_) s->send_data(channel, stamp_ns, payload);
  if (channel == events_index_) {
    event_history_.emplace_back(stamp_ns, std::string(payload));
    if (event_history_.size() > kEventHistory) event_history_.pop_front();
  }
}

void TelemetryServer::Impl::shut_down() {
  drain();
  stopping_ = true;
  timer_.cancel();
  beast::error_code ec;
  acceptor_.close(ec);
  linger(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(settings_.linger)));
}

void TelemetryServer::Impl::linger(std::chrono::steady_clock::time_point until) {
  bool idle = true;
  for (WsSession* s : ws_) idle = idle && s->idle();
  if (idle || std::chrono::steady_clock::now() >= until) {
    const std::set<WsSession*> open = ws_;
    for (WsSession* s : open) s->close();
    ioc_.stop();
    return;
  }
  timer_.expires_after(std::chrono::milliseconds(10));
  timer_.async_wait([this, until](beast::error_code) { linger(until); });
}

void TelemetryServer::Impl::add(WsSession* s) {
  ws_.insert(s);
  sessions_total_.fetch_add(1, std::memory_order_relaxed);
  clients_.store(static_cast<int>(ws_.size()));
}

void TelemetryServer::Impl::remove(WsSession* s) {
  ws_.erase(s);
  clients_.store(static_cast<int>(ws_.size()));
}

std::string TelemetryServer::Impl::server_info() const {
  return R"({"op":"serverInfo","name":)" + json_string(settings_.name) +
         R"(,"capabilities":[],"metadata":{"glidetrack_version":)" + json_string(GLIDETRACK_VERSION_STRING) +
         R"(,"time_base":"message time = UTC time of the run's first row + the row's t","actuator_limits":)" +
         json_string(limits_json_) + R"(},"sessionId":)" +
         json_string(session_id_) + "}";
}

std::string TelemetryServer::Impl::advertise() const {
  std::string s = R"({"op":"advertise","channels":[)";
  const std::vector<Channel>& channels = sink_->channels();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Channel& c = channels[i];
    if (i > 0) s += ',';
    s += R"({"id":)" + std::to_string(i + 1) + R"(,"topic":)" + json_string(c.topic) + R"(,"encoding":)" +
         json_string(c.encoding) + R"(,"schemaName":)" + json_string(c.schema_name) + R"(,"schema":)" +
         json_string(c.schema) + R"(,"schemaEncoding":)" + json_string(c.schema_encoding) + "}";
  }
  return s + "]}";
}

TelemetryServer::TelemetryServer(const TelemetrySettings& settings, const ActuatorLimits& limits) {
  validate(settings);
  impl_ = std::make_unique<Impl>(settings, limits);
}

TelemetryServer::~TelemetryServer() { stop(); }

int TelemetryServer::port() const { return impl_->port(); }
void TelemetryServer::stop() { impl_->stop(); }
void TelemetryServer::begin(const std::vector<std::string>& columns) { impl_->begin(columns); }
void TelemetryServer::row(const double* values, std::size_t n) { impl_->row(values, n); }
void TelemetryServer::event(double t, const std::string& text) { impl_->event(t, text); }
void TelemetryServer::end() {}
std::uint64_t TelemetryServer::dropped() const { return impl_->dropped(); }
std::uint64_t TelemetryServer::ring_drops() const { return impl_->ring_drops(); }
std::uint64_t TelemetryServer::sessions() const { return impl_->sessions(); }
int TelemetryServer::clients() const { return impl_->clients(); }

}  // namespace glidetrack
