#include "websocket_server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <atomic>
#include <chrono>
#include <deque>
#include <optional>
#include <vector>

#include "pogo/dds/graph_clock.hpp"
#include "pogo/foxglove/client_messages.hpp"
#include "pogo/foxglove/server_messages.hpp"
#include "pogo/foxglove_bridge/latency_histogram.hpp"

namespace pogo::foxglove_bridge {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace dds = pogo::dds;
namespace fg = pogo::foxglove;
using tcp = net::ip::tcp;

namespace {

// Boost 1.74's string_view is Boost's own, not std's.
std::string_view std_view(beast::string_view s) { return {s.data(), s.size()}; }


// The subprotocol to answer with from the client's offer (a comma-separated list), or empty when it offers none we
// speak. Foxglove and Lichtblick offer foxglove.websocket.v1 (newer ones foxglove.sdk.v1 too, the same protocol).
std::string choose_subprotocol(std::string_view offer) {
  bool sdk = false;
  while (!offer.empty()) {
    const auto comma = offer.find(',');
    std::string_view item = offer.substr(0, comma);
    offer = comma == std::string_view::npos ? std::string_view{} : offer.substr(comma + 1);
    while (!item.empty() && (item.front() == ' ' || item.front() == '\t')) item.remove_prefix(1);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\t')) item.remove_suffix(1);
    if (item == foxglove::kSubprotocol) return std::string(foxglove::kSubprotocol);
    sdk = sdk || item == foxglove::kSdkSubprotocol;
  }
  return sdk ? std::string(foxglove::kSdkSubprotocol) : std::string();
}

}  // namespace

// Owned by the server; its io_context owns the sessions (through their pending handlers), so it outlives them.
struct WebSocketServer::Impl {
  class Session;

  Impl(Hub& h, std::mutex& m, std::shared_ptr<spdlog::logger> l) : hub(h), mutex(m), log(std::move(l)), acceptor(ioc) {}

  void accept();
  void flush();

  Hub& hub;
  std::mutex& mutex;
  std::shared_ptr<spdlog::logger> log;
  net::io_context ioc;
  tcp::acceptor acceptor;
  std::atomic<std::size_t> served{0};
  std::mutex sessions_mutex;
  std::vector<std::weak_ptr<Session>> sessions;
};

class WebSocketServer::Impl::Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, Impl* server) : ws_(std::move(socket)), server_(server), peer_(describe_peer()) {}

  void start() {
    // The HTTP upgrade must come within 10 s: a connection that sends nothing holds no slot for long.
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(10));
    http::async_read(beast::get_lowest_layer(ws_), buffer_, request_,
                     beast::bind_front_handler(&Session::on_request, shared_from_this()));
  }

  /// Called from any thread: sends what the hub holds for this client, one frame at a time.
  void pump() { net::post(ws_.get_executor(), beast::bind_front_handler(&Session::write_next, shared_from_this())); }

  void close() {
    net::post(ws_.get_executor(), [self = shared_from_this()] {
      beast::error_code ec;
      beast::get_lowest_layer(self->ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
      beast::get_lowest_layer(self->ws_).close();
    });
  }

 private:
  std::string describe_peer() {
    beast::error_code ec;
    const auto ep = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
    return ec ? std::string("a client") : ep.address().to_string() + ":" + std::to_string(ep.port());
  }

  void on_request(beast::error_code ec, std::size_t) {
    if (ec) return;  // gone before its request (or timed out): nothing to tell
    if (!websocket::is_upgrade(request_)) {
      refuse_http(http::status::bad_request,
                  "This is the PogoDrone graph's Foxglove WebSocket server: open it in Foxglove or Lichtblick "
                  "(Open connection, Foxglove WebSocket) at ws://" + std::string(std_view(request_[http::field::host])) + "\n");
      return;
    }
    subprotocol_ = choose_subprotocol(std_view(request_[http::field::sec_websocket_protocol]));
    if (subprotocol_.empty()) {
      server_->log->warn("{}: refused a WebSocket that offers no Foxglove subprotocol (Sec-WebSocket-Protocol: '{}')", peer_,
                            std::string(std_view(request_[http::field::sec_websocket_protocol])));
      refuse_http(http::status::bad_request, "Sec-WebSocket-Protocol must offer foxglove.websocket.v1 (or foxglove.sdk.v1)\n");
      return;
    }
    beast::get_lowest_layer(ws_).expires_never();
    // Pings a silent peer and drops one that stays silent: a vanished browser frees its slot.
    websocket::stream_base::timeout t = websocket::stream_base::timeout::suggested(beast::role_type::server);
    t.idle_timeout = std::chrono::seconds(30);
    t.keep_alive_pings = true;
    ws_.set_option(t);
    ws_.set_option(websocket::stream_base::decorator([proto = subprotocol_](websocket::response_type& res) {
      res.set(http::field::sec_websocket_protocol, proto);
      res.set(http::field::server, "pogo-foxglove-bridge");
    }));
    // A frame larger than any client message the protocol needs closes the connection (Beast refuses it unread).
    ws_.read_message_max(foxglove::kMaxClientTextBytes + 1024);
    ws_.async_accept(request_, beast::bind_front_handler(&Session::on_accept, shared_from_this()));
  }

  void refuse_http(http::status status, const std::string& body) {
    auto res = std::make_shared<http::response<http::string_body>>(status, request_.version());
    res->set(http::field::content_type, "text/plain");
    res->set(http::field::server, "pogo-foxglove-bridge");
    res->body() = body;
    res->keep_alive(false);
    res->prepare_payload();
    http::async_write(beast::get_lowest_layer(ws_), *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      beast::get_lowest_layer(self->ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    });
  }

  void on_accept(beast::error_code ec) {
    if (ec) return;
    {
      std::lock_guard lock(server_->mutex);
      id_ = server_->hub.connect();
    }
    if (!id_) {
      server_->log->warn("{}: refused: every client slot is taken (clients.max_clients)", peer_);
      ws_.async_close(websocket::close_reason(websocket::close_code::try_again_later, "every client slot is taken (clients.max_clients)"),
                      [self = shared_from_this()](beast::error_code) {});
      return;
    }
    server_->log->info("{}: connected as client {} ({})", peer_, *id_, subprotocol_);
    ++server_->served;
    read();
    write_next();
  }

  void read() { ws_.async_read(in_, beast::bind_front_handler(&Session::on_read, shared_from_this())); }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      end(ec);
      return;
    }
    const auto data = in_.cdata();
    const std::span<const std::uint8_t> bytes(static_cast<const std::uint8_t*>(data.data()), data.size());
    {
      // The graph clock, as the DDS side's publishes give the hub: one timeline for its notices.
      std::lock_guard lock(server_->mutex);
      if (ws_.got_text()) {
        server_->hub.on_text(*id_, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), dds::graph_now_ns());
      } else {
        server_->hub.on_binary(*id_, bytes, dds::graph_now_ns());
      }
    }
    in_.consume(in_.size());
    write_next();
    read();
  }

  void write_next() {
    if (writing_ || !id_ || ended_) return;
    {
      std::lock_guard lock(server_->mutex);
      current_ = server_->hub.pop(*id_);
    }
    if (!current_) return;
    writing_ = true;
    ws_.text(current_->text);
    ws_.async_write(net::buffer(current_->bytes), beast::bind_front_handler(&Session::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    writing_ = false;
    if (ec) {
      end(ec);
      return;
    }
    // From the sample's source stamp to its frame handed to the kernel: what the client waits, less its network.
    if (const auto stamp = current_->text ? std::nullopt : fg::message_data_timestamp(current_->bytes)) {
      latency_.add(dds::graph_now_ns() - static_cast<std::int64_t>(*stamp));
    }
    write_next();
  }

  void end(beast::error_code ec) {
    if (ended_ || !id_) return;
    ended_ = true;
    ClientStats st;
    {
      std::lock_guard lock(server_->mutex);
      st = server_->hub.stats(*id_);
      server_->hub.disconnect(*id_);
    }
    const bool normal = ec == websocket::error::closed || ec == net::error::eof || ec == net::error::connection_reset ||
                        ec == net::error::operation_aborted;
    server_->log->info("{}: client {} {} ({} frames sent, {} messages dropped, {} messages refused; {} messages sent {:.2f} ms p50, "
                       "{:.2f} ms p99 after their source stamps)", peer_, *id_, normal ? "disconnected" : "dropped: " + ec.message(),
                       st.frames_sent, st.messages_dropped, st.refused, latency_.count(), latency_.quantile_ns(0.5) / 1e6,
                       latency_.quantile_ns(0.99) / 1e6);
  }

  websocket::stream<beast::tcp_stream> ws_;
  Impl* server_;
  std::string peer_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  std::string subprotocol_;
  beast::flat_buffer in_;
  std::optional<ClientId> id_;
  std::optional<Frame> current_;
  LatencyHistogram latency_;
  bool writing_ = false;
  bool ended_ = false;
};

void WebSocketServer::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [self = this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      auto s = std::make_shared<Session>(std::move(socket), self);
      {
        std::lock_guard lock(self->sessions_mutex);
        std::erase_if(self->sessions, [](const std::weak_ptr<Session>& w) { return w.expired(); });
        self->sessions.push_back(s);
      }
      s->start();
    } else {
      self->log->warn("accept: {}", ec.message());
    }
    self->accept();
  });
}

void WebSocketServer::Impl::flush() {
  std::lock_guard lock(sessions_mutex);
  for (const auto& w : sessions) {
    if (auto s = w.lock()) s->pump();
  }
}

WebSocketServer::WebSocketServer(const std::string& address, std::uint16_t port, Hub& hub, std::mutex& mutex,
                                 std::shared_ptr<spdlog::logger> log)
    : impl_(std::make_unique<Impl>(hub, mutex, std::move(log))) {
  beast::error_code ec;
  const auto addr = net::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("server.address " + address + ": " + ec.message());
  const tcp::endpoint ep(addr, port);
  impl_->acceptor.open(ep.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(ep, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " + ec.message() +
                             (ec == net::error::address_in_use ? " (is another bridge or a foxglove_bridge running? server.port)" : ""));
  }
}

WebSocketServer::~WebSocketServer() { stop(); }

void WebSocketServer::start() {
  impl_->accept();
  thread_ = std::thread([impl = impl_.get()] { impl->ioc.run(); });
}

void WebSocketServer::flush() { impl_->flush(); }

void WebSocketServer::stop() {
  if (!thread_.joinable()) return;
  net::post(impl_->ioc, [impl = impl_.get()] {
    beast::error_code ec;
    impl->acceptor.close(ec);
    std::lock_guard lock(impl->sessions_mutex);
    for (const auto& w : impl->sessions) {
      if (auto s = w.lock()) s->close();
    }
  });
  // Closing the sockets ends every handler; the thread's run() returns once none is left, or is stopped after 2 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!impl_->ioc.stopped() && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  impl_->ioc.stop();
  thread_.join();
}

std::uint16_t WebSocketServer::port() const {
  beast::error_code ec;
  return impl_->acceptor.local_endpoint(ec).port();
}

std::size_t WebSocketServer::clients_served() const { return impl_->served.load(); }

}  // namespace pogo::foxglove_bridge
