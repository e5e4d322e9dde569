#include "ros_process.hpp"

#include "usv/error.hpp"

#include <arpa/inet.h>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <netinet/in.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <spawn.h>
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

// This process's environment with `added` set over it.
std::vector<std::string> merged_environment(const std::vector<std::string>& added) {
  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    env[entry.substr(0, entry.find('='))] = entry;
  }
  for (const std::string& entry : added) env[entry.substr(0, entry.find('='))] = entry;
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

std::vector<std::string> master_argv(int port) {
  return {"rosmaster", "--core", "-p", std::to_string(port)};
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::vector<std::string>& environment, const std::string& log_path)
    : log_(log_path) {
  std::vector<std::string> args = argv, env = merged_environment(environment);
  std::vector<char*> c_args = c_strings(args), c_env = c_strings(env);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const int rc = posix_spawnp(&pid_, c_args[0], &actions, nullptr, c_args.data(), c_env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw InputError(argv[0] + ": cannot start (" + std::strerror(rc) + ")");
  }
}

ChildProcess::~ChildProcess() { stop(); }

bool ChildProcess::running() {
  if (pid_ < 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    pid_ = -1;
    return false;
  }
  return true;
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
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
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
  return {"ROS_MASTER_URI=" + master_uri, "ROS_IP=127.0.0.1", "ROS_HOME=" + ros_home,
          "ROS_LOG_DIR=" + ros_home + "/log"};
}

PrivateMaster::PrivateMaster(const std::string& ros_home) : PrivateMaster(ros_home, free_port()) {}

PrivateMaster::PrivateMaster(const std::string& ros_home, int port)
    : uri_("http://127.0.0.1:" + std::to_string(port)),
      process_(master_argv(port), ros_environment(uri_, ros_home),
               log_file(ros_home, "rosmaster.log")) {}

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
