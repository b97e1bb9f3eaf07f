#pragma once
// A real PostgreSQL server for the tests (issue 22: never skipped): initdb and
// pg_ctl (Debian's postgresql package, /usr/lib/postgresql/15/bin) on a
// temporary folder and a free local port, stopped and removed at the end.
// postgres refuses to run as root, and CI runs as root: then every command
// runs as the unprivileged user `postgres` (else `nobody`) through runuser,
// the folder chowned to it (CONTRIBUTING.md, "Environment traps").
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace wb::test {

class PgServer {
 public:
  // `durable`: the server's default fsync=on (benchmarks); the tests run with fsync=off.
  explicit PgServer(bool durable = false) : durable_(durable) {
    const char* bin = std::getenv("WB_PG_BIN");
    bin_ = bin ? bin : "/usr/lib/postgresql/15/bin";
    if (!std::filesystem::exists(bin_ + "/initdb"))
      throw std::runtime_error("no " + bin_ + "/initdb: install Debian's postgresql package (.ci/packages.txt)");
    char tmpl[] = "/tmp/wb_pg_XXXXXX";
    if (!::mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
    if (::geteuid() == 0) {
      const passwd* pw = ::getpwnam("postgres");
      if (!pw) pw = ::getpwnam("nobody");
      if (!pw) throw std::runtime_error("running as root, and neither user postgres nor nobody exists");
      if (::chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0) throw std::runtime_error("chown " + dir_ + " failed");
      as_ = std::string("runuser -u ") + pw->pw_name + " -- ";
    }
    port_ = freePort();
    run(bin_ + "/initdb -D " + dir_ + "/data -A trust -U weldbench -E UTF8 --no-sync >" + dir_ + "/initdb.log 2>&1",
        "initdb");
    start();
  }
  ~PgServer() {
    stop();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  PgServer(const PgServer&) = delete;
  PgServer& operator=(const PgServer&) = delete;

  void start() {
    run(bin_ + "/pg_ctl -D " + dir_ + "/data -l " + dir_ + "/server.log -w -t 60 -o \"-p " + std::to_string(port_) +
            " -k " + dir_ + " -c listen_addresses=127.0.0.1" + (durable_ ? "" : " -c fsync=off") +
            "\" start >/dev/null 2>&1",
        "pg_ctl start");
    running_ = true;
  }
  // Stops the server at once (-m fast: open connections are cut, as when a server goes down).
  void stop() {
    if (!running_) return;
    run(bin_ + "/pg_ctl -D " + dir_ + "/data -m fast -w stop >/dev/null 2>&1", "pg_ctl stop");
    running_ = false;
  }
  std::string url() const { return "postgresql://weldbench@127.0.0.1:" + std::to_string(port_) + "/postgres"; }
  // psql -Atc SQL on the database at `db_url` (default: url()), its output.
  std::string psql(const std::string& sql, const std::string& db_url = "") const {
    const std::string out = dir_ + "/psql.out";
    const std::string cmd =
        bin_ + "/psql '" + (db_url.empty() ? url() : db_url) + "' -Atc \"" + sql + "\" >" + out + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::string text;
    if (FILE* f = std::fopen(out.c_str(), "r")) {
      char buf[4096];
      std::size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
      std::fclose(f);
    }
    if (rc != 0) throw std::runtime_error("psql failed: " + text);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  }

 private:
  void run(const std::string& cmd, const std::string& what) {
    if (std::system((as_ + cmd).c_str()) != 0)
      throw std::runtime_error(what + " failed (see " + dir_ + "): " + as_ + cmd);
  }
  static int freePort() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      ::close(s);
      throw std::runtime_error("no free port");
    }
    const int port = ntohs(a.sin_port);
    ::close(s);
    return port;
  }

  std::string bin_, dir_, as_;
  int port_ = 0;
  bool running_ = false;
  bool durable_ = false;
};

}  // namespace wb::test
