#include "harness/review/review_server.h"

#include <httplib.h>
#include <openssl/rand.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "harness/core/error.h"
#include "harness/core/files.h"
#include "harness/core/paths.h"
#include "harness/core/printf_text.h"

namespace gooch::review {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop = true; }

// Compares in time independent of where the strings first differ.
bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookie_token(const httplib::Request& req) {
  const std::string cookies = req.get_header_value("Cookie");
  const std::string name = "gooch_review=";
  for (std::size_t at = cookies.find(name); at != std::string::npos; at = cookies.find(name, at + 1)) {
    if (at == 0 || cookies[at - 1] == ' ' || cookies[at - 1] == ';') {
      const std::size_t start = at + name.size();
      return cookies.substr(start, cookies.find(';', start) - start);
    }
  }
  return "";
}

std::string content_type(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".png") return "image/png";
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".xml") return "application/xml";
  return "application/octet-stream";
}

// The session: what the server may serve, and what it accepted (for undo).
class Session {
 public:
  Session(const suite::Suite& suite, const accept::RunManifest& run, std::FILE* console)
      : suite_(suite), run_(run), console_(console) {
    served_.insert("index.html");
    served_.insert("results.json");
    for (const report::CaseResult& c : run.results.cases) {
      for (const auto& [role, path] : c.images) served_.insert(path);
      if (c.manifest) served_.insert(c.manifest->actual);
    }
  }

  // The bytes of a file of the run the page may load, by its URL path
  // (without the leading '/'); nullopt for anything else.
  std::optional<std::string> file(const std::string& path) const {
    const std::string name = path.empty() ? "index.html" : path;
    if (!served_.count(name)) return std::nullopt;
    const fs::path full = run_.dir / name;
    if (!resolves_inside(full, run_.dir) || !input_exists(full)) return std::nullopt;
    return read_input_file(full, kMaxImageFileBytes, "report file");
  }

  json state() const {
    const std::lock_guard lock(mutex_);
    json accepted = json::object();
    for (const auto& [name, a] : accepted_) {
      accepted[name] = {{"baseline", a.target.lexically_relative(suite_.dir).generic_string()},
                        {"renderer_key", a.key}};
    }
    return {{"suite", suite_.name}, {"run", run_.results_file.string()}, {"accepted", accepted}};
  }

  // Accepts `names` (all checked first: one refused, none written).
  json accept_cases(const std::vector<std::string>& names) {
    const std::lock_guard lock(mutex_);
    accept::BlessFromOptions options;
    options.only_cases = names;
    const std::vector<accept::Acceptance> plan = accept::plan_acceptance(suite_, run_, options);
    std::vector<accept::Accepted> done = accept::accept(suite_, plan);
    json out = json::array();
    for (accept::Accepted& a : done) {
      std::fprintf(console_, "review: %s\n", accept::accepted_line(a, suite_).c_str());
      out.push_back(a.case_name);
      auto it = accepted_.find(a.case_name);
      if (it != accepted_.end()) {
        // Accepted twice: undo goes back to what was there before the first.
        a.previous = it->second.previous;
        accepted_.erase(it);
      }
      accepted_.emplace(a.case_name, std::move(a));
    }
    std::fflush(console_);
    return out;
  }

  json undo_cases(const std::vector<std::string>& names) {
    const std::lock_guard lock(mutex_);
    for (const std::string& n : names) {
      if (!accepted_.count(n)) throw Error(ExitCode::input, "undo: case '" + n + "' was not accepted in this session");
    }
    json out = json::array();
    for (const std::string& n : names) {
      accept::undo(suite_, accepted_.at(n));
      accepted_.erase(n);
      std::fprintf(console_, "review: undid %s\n", n.c_str());
      out.push_back(n);
    }
    std::fflush(console_);
    return out;
  }

 private:
  const suite::Suite& suite_;
  const accept::RunManifest& run_;
  std::FILE* console_;
  std::set<std::string> served_;
  mutable std::mutex mutex_;
  std::map<std::string, accept::Accepted> accepted_;  // guarded by mutex_
};

std::vector<std::string> case_names(const std::string& body) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::exception& e) {
    throw Error(ExitCode::input, std::string("request body: not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array() || j["cases"].empty()) {
    throw Error(ExitCode::input, "request body: expected {\"cases\": [\"name\", ...]} with at least one name");
  }
  std::vector<std::string> names;
  for (const json& n : j["cases"]) {
    if (!n.is_string()) throw Error(ExitCode::input, "request body: cases: expected strings, got " + n.dump());
    names.push_back(n.get<std::string>());
  }
  return names;
}

void reply_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

}  // namespace

std::string random_token(int bytes) {
  std::vector<unsigned char> raw(static_cast<std::size_t>(bytes));
  if (RAND_bytes(raw.data(), bytes) != 1) throw Error(ExitCode::internal, "OpenSSL: RAND_bytes failed");
  std::string out;
  for (unsigned char b : raw) out += printf_text("%02x", b);
  return out;
}

int serve_review(const suite::Suite& suite, const accept::RunManifest& run, const ReviewOptions& options) {
  Session session(suite, run, options.console);
  const std::string token = random_token();
  httplib::Server server;
  const std::string host = "127.0.0.1";
  const int port = options.port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, options.port) ? options.port : -1);
  if (port <= 0) {
    throw Error(ExitCode::output, "review: cannot listen on " + host + ":" + std::to_string(options.port) +
                                      " (in use, or not allowed)");
  }
  const std::string authority = host + ":" + std::to_string(port);
  std::atomic<std::int64_t> last_request_ms{0};
  const auto now_ms = [] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  last_request_ms = now_ms();

  server.set_pre_routing_handler([&](const httplib::Request& req, httplib::Response& res) {
    last_request_ms = now_ms();
    const std::string host_header = req.get_header_value("Host");
    const bool right_host = host_header == authority || host_header == "localhost:" + std::to_string(port);
    const std::string given = req.has_param("token") ? req.get_param_value("token")
                              : req.has_header("X-Gooch-Token") ? req.get_header_value("X-Gooch-Token")
                                                                : cookie_token(req);
    if (!right_host || !same_token(given, token)) {
      res.status = 403;
      res.set_content("403 forbidden: open the URL gooch review printed (it carries the token)\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    res.set_header("Set-Cookie", "gooch_review=" + token + "; Path=/; HttpOnly; SameSite=Strict");
    res.set_header("Cache-Control", "no-store");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server.Get("/api/state", [&](const httplib::Request&, httplib::Response& res) { reply_json(res, 200, session.state()); });
  const auto action = [&](auto&& act) {
    return [&, act](const httplib::Request& req, httplib::Response& res) {
      try {
        reply_json(res, 200, {{"done", act(case_names(req.body))}, {"state", session.state()}});
      } catch (const Error& e) {
        // The request's fault (a case not in the manifest, a refusal): 409 with why; nothing was written.
        reply_json(res, e.code() == ExitCode::output ? 500 : 409, {{"error", e.what()}, {"state", session.state()}});
      }
    };
  };
  server.Post("/api/accept", action([&](const std::vector<std::string>& n) { return session.accept_cases(n); }));
  server.Post("/api/undo", action([&](const std::vector<std::string>& n) { return session.undo_cases(n); }));
  server.Get(R"(/(.*))", [&](const httplib::Request& req, httplib::Response& res) {
    const std::string path = req.matches[1];
    if (const std::optional<std::string> bytes = session.file(path)) {
      res.set_content(*bytes, content_type(path.empty() ? "index.html" : path).c_str());
    } else {
      res.status = 404;
      res.set_content("404: not a file of this report\n", "text/plain");
    }
  });

  g_stop = false;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::thread watcher([&] {
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (options.exit_after_idle_s > 0 && now_ms() - last_request_ms > std::int64_t(options.exit_after_idle_s * 1000)) {
        std::fprintf(options.console, "review: no request for %g s: stopping\n", options.exit_after_idle_s);
        break;
      }
    }
    server.stop();
  });
  const auto listed = std::count_if(run.results.cases.begin(), run.results.cases.end(),
                                    [](const report::CaseResult& c) { return c.manifest.has_value(); });
  std::fprintf(options.console, "review: %ld case%s to accept from %s into %s\nreview: http://%s/?token=%s\n",
               long(listed), listed == 1 ? "" : "s", run.results_file.string().c_str(), suite.dir.string().c_str(),
               authority.c_str(), token.c_str());
  std::fflush(options.console);
  server.listen_after_bind();
  g_stop = true;
  watcher.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::fprintf(options.console, "review: stopped\n");
  return 0;
}

}  // namespace gooch::review
