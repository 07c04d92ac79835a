// The only translation unit that includes Boost.Beast (it is heavy to compile).
#include "fsnav/spy/foxglove_bridge.hpp"

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "fsnav/common/shutdown.hpp"
#include "fsnav/spy/fsnav_idl.hpp"
#include "fsnav/spy/tap_set.hpp"

namespace fsnav::spy {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;
using namespace std::chrono_literals;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr uint8_t kMessageDataOpcode = 0x01;
// Samples handed from the DDS thread to the network thread and not yet sent on: past this the
// DDS thread drops rather than queue without bound when the network thread falls behind.
constexpr int kMaxPendingSamples = 1024;

enum class StatusLevel { Info = 0, Warning = 1, Error = 2 };

std::string status_message(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

// True when the comma-separated Sec-WebSocket-Protocol list offers `wanted`.
bool offers_subprotocol(std::string_view offered, std::string_view wanted) {
  while (!offered.empty()) {
    const size_t comma = offered.find(',');
    std::string_view token = offered.substr(0, comma);
    while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
    while (!token.empty() && token.back() == ' ') token.remove_suffix(1);
    if (token == wanted) return true;
    if (comma == std::string_view::npos) break;
    offered.remove_prefix(comma + 1);
  }
  return false;
}

struct Advertised {
  uint32_t id;
  const TopicCodec* codec;
};

class Server;

// One WebSocket client. All its members are touched on the network thread only.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, Server& server) : ws_(std::move(socket)), server_(server) {}
  void start();
  // Queues the sample for this client when it subscribed to the channel.
  void offer(uint32_t channel, const SerializedSample& sample);
  std::string peer() const { return peer_; }

 private:
  void on_request(beast::error_code ec);
  void refuse(http::status status, const std::string& why);
  void on_accept(beast::error_code ec);
  void read_next();
  void on_read(beast::error_code ec);
  void handle(const std::string& text);
  void subscribe(const json& subscriptions);
  void unsubscribe(const json& ids);
  void send(std::string bytes, bool text);
  void write_next();
  void end(const std::string& why);

  websocket::stream<beast::tcp_stream> ws_;
  Server& server_;
  std::string peer_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  std::map<uint32_t, uint32_t> subscriptions_;  // channel id -> the client's subscription id
  struct Outgoing {
    std::string bytes;
    bool text;
  };
  std::deque<Outgoing> queue_;
  size_t queued_bytes_ = 0;
  bool writing_ = false;
  bool open_ = false;
  size_t dropped_ = 0;
};

class Server {
 public:
  Server(asio::io_context& io, const dds::Participant& participant, const BridgeOptions& options, std::ostream& log)
      : io_(io), acceptor_(io), options_(options), log_(log), codecs_(topic_codecs()) {
    const tcp::endpoint endpoint(asio::ip::make_address(options.address), static_cast<unsigned short>(options.port));
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen();
    json channels = json::array();
    for (const auto& codec : codecs_) {
      const uint32_t id = static_cast<uint32_t>(advertised_.size() + 1);
      advertised_.push_back({id, codec.get()});
      channels.push_back({{"id", id},
                          {"topic", codec->name()},
                          {"encoding", kMessageEncoding},
                          {"schemaName", codec->type()},
                          {"schema", fsnav_idl()},
                          {"schemaEncoding", kSchemaEncoding}});
    }
    advertise_ = json{{"op", "advertise"}, {"channels", channels}}.dump();
    server_info_ = json{{"op", "serverInfo"},
                        {"name", "fsnav-spy bridge"},
                        {"capabilities", json::array()},
                        {"metadata", {{"dds_domain", std::to_string(participant.domain())}}},
                        {"sessionId", std::to_string(std::chrono::system_clock::now().time_since_epoch().count())}}
                       .dump();
    log_ << "fsnav-spy bridge: ws://" << options.address << ":" << acceptor_.local_endpoint().port() << " ("
         << kSubprotocol << "), " << advertised_.size() << " topics of domain " << participant.domain() << std::endl;
  }

  void accept() {
    acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // the acceptor was closed: shutting down
      auto session = std::make_shared<Session>(std::move(socket), *this);
      sessions_.insert(session);
      session->start();
      accept();
    });
  }

  // Called on the network thread with a sample the DDS thread took.
  void broadcast(uint32_t channel, const SerializedSample& sample) {
    for (const auto& session : sessions_) session->offer(channel, sample);
  }

  void forget(const std::shared_ptr<Session>& session, const std::string& why) {
    if (sessions_.erase(session)) log_ << "fsnav-spy bridge: client " << session->peer() << " left (" << why << ")" << std::endl;
  }

  void stop() {
    beast::error_code ignored;
    acceptor_.close(ignored);
    sessions_.clear();
  }

  const std::vector<Advertised>& advertised() const { return advertised_; }
  bool knows_channel(uint32_t id) const { return id >= 1 && id <= advertised_.size(); }
  const std::string& server_info() const { return server_info_; }
  const std::string& advertise() const { return advertise_; }
  size_t client_queue_bytes() const { return options_.client_queue_bytes; }
  std::ostream& log() { return log_; }
  const std::vector<std::unique_ptr<TopicCodec>>& codecs() const { return codecs_; }

 private:
  asio::io_context& io_;
  tcp::acceptor acceptor_;
  BridgeOptions options_;
  std::ostream& log_;
  std::vector<std::unique_ptr<TopicCodec>> codecs_;
  std::vector<Advertised> advertised_;
  std::string advertise_, server_info_;
  std::set<std::shared_ptr<Session>> sessions_;
};

void Session::start() {
  beast::error_code ec;
  const auto remote = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  peer_ = ec ? "?" : remote.address().to_string() + ":" + std::to_string(remote.port());
  beast::get_lowest_layer(ws_).expires_after(10s);  // for the HTTP upgrade request
  http::async_read(beast::get_lowest_layer(ws_), buffer_, request_,
                   [self = shared_from_this()](beast::error_code ec, size_t) { self->on_request(ec); });
}

void Session::on_request(beast::error_code ec) {
  if (ec) return end("no upgrade request: " + ec.message());
  if (!websocket::is_upgrade(request_))
    return refuse(http::status::upgrade_required, "this is a Foxglove WebSocket server: connect with WebSocket, subprotocol foxglove.websocket.v1\n");
  const auto offered = request_[http::field::sec_websocket_protocol];
  if (!offers_subprotocol(std::string_view(offered.data(), offered.size()), kSubprotocol))
    return refuse(http::status::bad_request, "the client must offer the WebSocket subprotocol foxglove.websocket.v1\n");
  beast::get_lowest_layer(ws_).expires_never();
  ws_.auto_fragment(false);  // one frame per message: clients reassemble nothing
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
    response.set(http::field::sec_websocket_protocol, kSubprotocol);
    response.set(http::field::server, "fsnav-spy bridge");
  }));
  ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
}

void Session::refuse(http::status status, const std::string& why) {
  auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
  response->set(http::field::content_type, "text/plain");
  response->body() = why;
  response->prepare_payload();
  http::async_write(beast::get_lowest_layer(ws_), *response,
                    [self = shared_from_this(), response, why](beast::error_code, size_t) {
                      self->end("refused: " + why.substr(0, why.size() - 1));
                    });
}

void Session::on_accept(beast::error_code ec) {
  if (ec) return end("handshake failed: " + ec.message());
  open_ = true;
  server_.log() << "fsnav-spy bridge: client " << peer_ << " connected" << std::endl;
  send(server_.server_info(), true);
  send(server_.advertise(), true);
  read_next();
}

void Session::read_next() {
  buffer_.clear();
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, size_t) { self->on_read(ec); });
}

void Session::on_read(beast::error_code ec) {
  if (ec) return end(ec == websocket::error::closed ? "closed" : ec.message());
  if (ws_.got_text()) {
    handle(beast::buffers_to_string(buffer_.data()));
  } else {
    send(status_message(StatusLevel::Error, "binary client messages are not supported (no clientPublish)"), true);
  }
  read_next();
}

// One JSON message of the client; anything wrong is answered with a status message naming it.
void Session::handle(const std::string& text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object() || !message.contains("op") || !message["op"].is_string())
    return send(status_message(StatusLevel::Error, "not a JSON object with a string \"op\""), true);
  const std::string op = message["op"];
  try {
    if (op == "subscribe") return subscribe(message.at("subscriptions"));
    if (op == "unsubscribe") return unsubscribe(message.at("subscriptionIds"));
  } catch (const json::exception& e) {
    return send(status_message(StatusLevel::Error, op + ": " + e.what()), true);
  }
  send(status_message(StatusLevel::Warning, "op '" + op + "' is not supported by this server"), true);
}

void Session::subscribe(const json& subscriptions) {
  for (const auto& subscription : subscriptions) {
    const uint32_t id = subscription.at("id").get<uint32_t>();
    const uint32_t channel = subscription.at("channelId").get<uint32_t>();
    if (!server_.knows_channel(channel)) {
      send(status_message(StatusLevel::Error, "subscribe: no channel " + std::to_string(channel)), true);
      continue;
    }
    subscriptions_[channel] = id;  // one subscription per channel: a new one replaces the old
  }
}

void Session::unsubscribe(const json& ids) {
  for (const auto& id : ids) {
    const uint32_t subscription = id.get<uint32_t>();
    for (auto it = subscriptions_.begin(); it != subscriptions_.end();)
      it = it->second == subscription ? subscriptions_.erase(it) : std::next(it);
  }
}

void Session::offer(uint32_t channel, const SerializedSample& sample) {
  const auto subscription = subscriptions_.find(channel);
  if (!open_ || subscription == subscriptions_.end()) return;
  const size_t frame_size = 13 + sample.cdr.size();
  if (queued_bytes_ + frame_size > server_.client_queue_bytes()) {
    if (dropped_++ == 0) {
      send(status_message(StatusLevel::Warning, "this client reads too slowly: messages are being dropped"), true);
      server_.log() << "fsnav-spy bridge: client " << peer_ << " reads too slowly; dropping its messages" << std::endl;
    }
    return;
  }
  std::string frame;
  frame.reserve(frame_size);
  frame.push_back(static_cast<char>(kMessageDataOpcode));
  for (int i = 0; i < 4; ++i) frame.push_back(static_cast<char>((subscription->second >> (8 * i)) & 0xff));
  for (int i = 0; i < 8; ++i) frame.push_back(static_cast<char>((sample.receive_time_ns >> (8 * i)) & 0xff));
  frame += sample.cdr;
  send(std::move(frame), false);
}

void Session::send(std::string bytes, bool text) {
  queued_bytes_ += bytes.size();
  queue_.push_back({std::move(bytes), text});
  write_next();
}

void Session::write_next() {
  if (writing_ || queue_.empty() || !open_) return;
  writing_ = true;
  ws_.text(queue_.front().text);
  ws_.async_write(asio::buffer(queue_.front().bytes), [self = shared_from_this()](beast::error_code ec, size_t) {
    self->writing_ = false;
    self->queued_bytes_ -= self->queue_.front().bytes.size();
    self->queue_.pop_front();
    if (ec) return self->end("send failed: " + ec.message());
    self->write_next();
  });
}

void Session::end(const std::string& why) {
  open_ = false;
  server_.forget(shared_from_this(), why);
}

// Takes every topic's serialized samples and hands them to the network thread.
// `pending` counts samples posted and not yet broadcast; it outlives the network thread.
void pump_samples(const dds::Participant& participant, Server& server, asio::io_context& io,
                  std::atomic<int>& pending) {
  std::vector<const TopicCodec*> codecs;
  std::map<const TopicCodec*, uint32_t> channel_of;
  for (const auto& advertised : server.advertised()) {
    codecs.push_back(advertised.codec);
    channel_of[advertised.codec] = advertised.id;
  }
  TapSet<SerializedTap> taps(participant, codecs,
                             [&](const TopicCodec& codec) { return codec.open_serialized_tap(participant); });
  size_t dropped = 0;
  while (!ShutdownSignal::requested()) {
    taps.drain(100ms, [&](const TopicCodec& codec, SerializedSample& sample) {
      if (pending.load() >= kMaxPendingSamples) {
        ++dropped;
        return;
      }
      ++pending;
      asio::post(io, [&server, &pending, channel = channel_of[&codec],
                      shared = std::make_shared<SerializedSample>(std::move(sample))] {
        server.broadcast(channel, *shared);
        --pending;
      });
    });
  }
  if (dropped > 0) server.log() << "fsnav-spy bridge: " << dropped << " samples dropped: the network thread fell behind" << std::endl;
}

}  // namespace

int run_bridge(const dds::Participant& participant, const BridgeOptions& options, std::ostream& log) {
  std::atomic<int> pending{0};
  asio::io_context io;
  Server server(io, participant, options, log);
  server.accept();
  asio::steady_timer poll(io);
  std::function<void()> watch_shutdown = [&] {
    poll.expires_after(100ms);
    poll.async_wait([&](beast::error_code) {
      if (ShutdownSignal::requested()) {
        server.stop();
        io.stop();
      } else {
        watch_shutdown();
      }
    });
  };
  watch_shutdown();
  std::thread network([&] { io.run(); });
  pump_samples(participant, server, io, pending);
  network.join();
  log << "fsnav-spy bridge: stopped" << std::endl;
  return 0;
}

}  // namespace fsnav::spy
