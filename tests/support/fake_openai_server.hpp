// A fake OpenAI-compatible chat server on loopback, standing in for the VLM server in the planner's
// and the daemon's integration tests. It records every request (body and headers) and answers from
// a script: status, body and an optional delay. The script sees the request's index, and may see its
// body too (a scripted VLM that answers what the request asks for: tests/support/scripted_vlm.hpp).
#pragma once

#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/openai_completion.hpp"  // completion(), the replies it is scripted with

namespace robostral::planner::testing {

struct FakeReply {
  int status = 200;
  std::string body;
  int delay_ms = 0;
  bool chunked = false;  // sent with chunked transfer encoding: no Content-Length announces the size
};

struct RecordedRequest {
  std::string body;
  std::string authorization;
};

class FakeOpenAiServer {
 public:
  // script(k) answers the k-th request (0-based).
  explicit FakeOpenAiServer(std::function<FakeReply(std::size_t)> script)
      : FakeOpenAiServer(
            [script = std::move(script)](std::size_t k, const std::string&) { return script(k); }) {}
  // script(k, body) answers the k-th request, whose body is `body`.
  explicit FakeOpenAiServer(std::function<FakeReply(std::size_t, const std::string&)> script)
      : script_(std::move(script)) {
    server_.Post("/v1/chat/completions",
                 [this](const httplib::Request& request, httplib::Response& response) {
                   std::size_t index = 0;
                   {
                     std::lock_guard<std::mutex> lock(mutex_);
                     index = requests_.size();
                     requests_.push_back({request.body, request.get_header_value("Authorization")});
                   }
                   const FakeReply reply = script_(index, request.body);
                   // Sleep in slices so the server can shut down while a reply is delayed.
                   for (int waited = 0; waited < reply.delay_ms && !stopping_.load(); waited += 5) {
                     std::this_thread::sleep_for(std::chrono::milliseconds(5));
                   }
                   response.status = reply.status;
                   if (reply.chunked) {
                     send_chunked(response, reply.body);
                   } else {
                     response.set_content(reply.body, "application/json");
                   }
                 });
    server_.set_keep_alive_max_count(1000);         // keep one connection for a whole test
    port_ = server_.bind_to_any_port("127.0.0.1");  // listening from here on: no race with the client
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // stop() does nothing before the accept loop runs, so never hand out a server not yet running.
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~FakeOpenAiServer() {
    stopping_ = true;
    server_.stop();
    thread_.join();
  }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1/chat/completions"; }
  std::vector<RecordedRequest> requests() {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }

 private:
  static void send_chunked(httplib::Response& response, std::string body) {
    response.set_chunked_content_provider(
        "application/json", [body = std::move(body)](std::size_t offset, httplib::DataSink& sink) {
          constexpr std::size_t kChunk = std::size_t{16} * 1024;
          if (offset >= body.size()) {
            sink.done();
            return true;
          }
          return sink.write(body.data() + offset, std::min(kChunk, body.size() - offset));
        });
  }

  std::function<FakeReply(std::size_t, const std::string&)> script_;
  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;
  std::vector<RecordedRequest> requests_;
};

}  // namespace robostral::planner::testing
