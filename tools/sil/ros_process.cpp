#include "ros_process.hpp"

#include "usv/error.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <netinet/in.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace usv::sil {
namespace {

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// This process's environment with `added` set over it; an entry without '=' unsets that name.
std::vector<std::string> merged_environment(const std::vector<std::string>& added) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    env[entry.substr(0, entry.find('='))] = entry;
  }
  for (const std::string& entry : added) {
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos) {
      env.erase(entry);
    } else {
      env[entry.substr(0, equals)] = entry;
    }
  }
  std::vector<std::string> out;
  for (auto& [name, entry] : env) out.push_back(entry);
  return out;
}

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// `name` in `folder`, which is created first.
std::string log_file(const std::string& folder, const std::string& name) {
  std::filesystem::create_directories(folder);
  return folder + "/" + name;
}

bool accepts_connections(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool ok =
      fd >= 0 && connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  if (fd >= 0) close(fd);
  return ok;
}

std::vector<std::string> master_argv(int port) {
  return {"rosmaster", "--core", "-p", std::to_string(port)};
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::vector<std::string>& environment, const std::string& log_path)
    : log_(log_path) {
  std::vector<std::string> args = argv, env = merged_environment(environment);
  std::vector<char*> c_args = c_strings(args), c_env = c_strings(env);
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(log_path + ": cannot write (" + std::strerror(errno) + ")");
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) {
    // the child: only async-signal-safe calls until exec. It dies with this process (even
    // killed), starts with default signals (SIGINT stops it even if we ignore SIGINT) and
    // inherits no descriptor but its log (none of roscpp's sockets)
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int null = open("/dev/null", O_RDONLY);
    if (null < 0 || dup2(null, STDIN_FILENO) < 0 || dup2(log, STDOUT_FILENO) < 0 ||
        dup2(log, STDERR_FILENO) < 0) {
      _exit(127);
    }
    close_range(3, ~0U, 0);
    execvpe(c_args[0], c_args.data(), c_env.data());
    const char why[] = "cannot execute ";
    if (write(STDERR_FILENO, why, sizeof why - 1) < 0 ||
        write(STDERR_FILENO, c_args[0], std::strlen(c_args[0])) < 0) {
      _exit(127);
    }
    _exit(127);
  }
  const int error = errno;
  close(log);
  if (pid_ < 0) {
    pid_ = -1;
    throw InputError(argv[0] + ": cannot start (" + std::strerror(error) + ")");
  }
}

ChildProcess::~ChildProcess() { stop(); }

bool ChildProcess::running() {
  if (pid_ < 0) return false;
  int status = 0;
  pid_t r = 0;
  do {
    r = waitpid(pid_, &status, WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r == 0) return true;
  // exited, or (r < 0) no longer ours to wait for: never signal that id again
  status_ = r == pid_ ? (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) : -1;
  pid_ = -1;
  return false;
}

std::string ChildProcess::last_log_line() const {
  std::ifstream in(log_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

int ChildProcess::stop() {
  if (!running()) return status_;
  kill(pid_, SIGINT);
  for (int waited = 0; waited < 5000 && running(); waited += 10) sleep_ms(10);
  if (running()) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    status_ = 128 + SIGKILL;
    pid_ = -1;
  }
  return status_;
}

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t size = sizeof address;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) != 0) {
    if (fd >= 0) close(fd);
    throw InputError("no free loopback port for a ROS master");
  }
  close(fd);
  return ntohs(address.sin_port);
}

std::vector<std::string> ros_environment(const std::string& master_uri,
                                         const std::string& ros_home) {
  // ROS_HOSTNAME would take precedence over ROS_IP: unset, so everything stays on loopback
  return {"ROS_MASTER_URI=" + master_uri, "ROS_IP=127.0.0.1", "ROS_HOSTNAME",
          "ROS_HOME=" + ros_home, "ROS_LOG_DIR=" + ros_home + "/log"};
}

PrivateMaster::PrivateMaster(const std::string& ros_home) : PrivateMaster(ros_home, free_port()) {}

PrivateMaster::PrivateMaster(const std::string& ros_home, int port)
    : uri_("http://127.0.0.1:" + std::to_string(port)),
      process_(master_argv(port), ros_environment(uri_, ros_home),
               log_file(ros_home, "rosmaster.log")) {
  // listening on its port, or it has exited (the port was taken after free_port, say)
  for (int waited = 0; !accepts_connections(port); waited += 20) {
    if (!process_.running() || waited > 20000) {
      throw InputError("rosmaster on port " + std::to_string(port) +
                       " did not start: " + process_.last_log_line());
    }
    sleep_ms(20);
  }
}

void connect_to_master(const std::string& master_uri, const std::string& name, double timeout_s) {
  const std::map<std::string, std::string> remappings = {{"__master", master_uri},
                                                         {"__ip", "127.0.0.1"}};
  ros::init(remappings, name, ros::init_options::NoSigintHandler);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw InputError("ROS master " + master_uri + ": no answer within " +
                       std::to_string(static_cast<int>(timeout_s)) + " s");
    }
    sleep_ms(50);
  }
}

}  // namespace usv::sil
