#pragma once
// Processes a software-in-the-loop run starts and stops itself
// (docs/deployment.md#software-in-the-loop): a private ROS master on a free loopback port and the
// policy nodes, each stopped by its own process id, never by name.

#include <string>
#include <vector>

namespace usv::sil {

/// A child process with its output in a log file; stopped (SIGINT, then SIGKILL after 5 s) when
/// destroyed, and sent SIGTERM by the kernel if this process dies first.
class ChildProcess {
 public:
  /// Starts `argv` (argv[0] a path or a name on PATH) with `environment` over this process's
  /// ("NAME=value"; "NAME" unsets it); throws InputError when it cannot start.
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& environment,
               const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// True while it runs; once it has exited, its exit status is in exit_status().
  bool running();
  int exit_status() const { return status_; }
  const std::string& log_path() const { return log_; }
  /// The last non-empty line of its log (why it exited, usually).
  std::string last_log_line() const;
  /// SIGINT, waits up to 5 s, then SIGKILL; returns its exit status.
  int stop();

 private:
  int pid_ = -1;
  int status_ = -1;
  std::string log_;
};

/// A loopback TCP port that was free a moment ago.
int free_port();

/// The ROS environment of a run in `ros_home`: ROS_MASTER_URI, ROS_IP, ROS_HOME and ROS_LOG_DIR.
std::vector<std::string> ros_environment(const std::string& master_uri,
                                         const std::string& ros_home);

/// A private `rosmaster --core` on a free port, stopped when destroyed.
class PrivateMaster {
 public:
  /// Starts it with its log and state under `ros_home`; throws InputError when rosmaster is
  /// missing or does not start.
  explicit PrivateMaster(const std::string& ros_home);
  const std::string& uri() const { return uri_; }

 private:
  PrivateMaster(const std::string& ros_home, int port);
  std::string uri_;
  ChildProcess process_;
};

/// ros::init for this process as node `name` against `master_uri` (loopback), then waits up
/// to `timeout_s` for the master to answer; throws InputError if it does not.
void connect_to_master(const std::string& master_uri, const std::string& name, double timeout_s);

}  // namespace usv::sil
