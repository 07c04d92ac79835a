#pragma once
// A one-connection-at-a-time HTTP/1.1 server on 127.0.0.1 (port chosen by the kernel) for
// tests of the openai backend. The handler gets the request body and returns the raw
// bytes to send (status line, headers, body), so tests can send truncated or odd replies.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

namespace fsnav::test {

struct StubReply {
  std::string raw;
  std::chrono::milliseconds delay{0};  // before replying (a hang)
};

class HttpStub {
 public:
  using Handler = std::function<StubReply(const std::string& body)>;

  explicit HttpStub(Handler handler) : handler_(std::move(handler)) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    ::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof(address));
    ::listen(listener_, 8);
    socklen_t length = sizeof(address);
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { serve(); });
  }

  ~HttpStub() {
    stopping_ = true;
    ::shutdown(listener_, SHUT_RDWR);
    ::close(listener_);
    thread_.join();
  }

  std::string base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  int requests() const { return requests_.load(); }
  std::string last_body() const { return last_body_; }

  static StubReply json(int status, const std::string& body, const std::string& extra_headers = "") {
    return {"HTTP/1.1 " + std::to_string(status) + " X\r\nContent-Type: application/json\r\nContent-Length: " +
            std::to_string(body.size()) + "\r\nConnection: close\r\n" + extra_headers + "\r\n" + body};
  }

 private:
  void serve() {
    while (!stopping_) {
      const int connection = ::accept(listener_, nullptr, nullptr);
      if (connection < 0) return;
      const std::string body = read_request(connection);
      ++requests_;
      last_body_ = body;
      const StubReply reply = handler_(body);
      const auto until = std::chrono::steady_clock::now() + reply.delay;
      while (std::chrono::steady_clock::now() < until && !stopping_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      ::send(connection, reply.raw.data(), reply.raw.size(), MSG_NOSIGNAL);
      ::close(connection);
    }
  }

  static std::string read_request(int connection) {
    std::string data;
    char buffer[8192];
    size_t header_end = std::string::npos;
    size_t content_length = 0;
    for (;;) {
      const ssize_t n = ::recv(connection, buffer, sizeof(buffer), 0);
      if (n <= 0) break;
      data.append(buffer, static_cast<size_t>(n));
      if (header_end == std::string::npos) {
        header_end = data.find("\r\n\r\n");
        if (header_end == std::string::npos) continue;
        const size_t at = data.find("Content-Length: ");
        if (at != std::string::npos && at < header_end) content_length = std::stoul(data.substr(at + 16));
      }
      if (data.size() >= header_end + 4 + content_length) break;
    }
    return header_end == std::string::npos ? "" : data.substr(header_end + 4);
  }

  Handler handler_;
  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> requests_{0};
  std::string last_body_;
  std::thread thread_;
};

}  // namespace fsnav::test
