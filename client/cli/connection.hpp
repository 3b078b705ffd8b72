#pragma once
// How the CLI reaches the daemon: server address, token, deadline, and the mapping from
// gRPC status to the documented exit codes.
#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "landslide/v1/service.grpc.pb.h"

namespace landslide::cli {

// Exit codes (docs/cli.md): scripts can tell "retry later" from "fix your input".
enum ExitCode : int {
  kOk = 0,
  kJobFailed = 1,     // the job ended FAILED or CANCELLED
  kInvalid = 2,       // usage error or INVALID_ARGUMENT
  kNotFound = 3,      // NOT_FOUND
  kUnavailable = 4,   // UNAVAILABLE or DEADLINE_EXCEEDED: retryable
  kOther = 5,         // anything else (auth, permission, limits, ...)
};

struct GlobalOptions {
  std::string server;     // --server, else $LANDSLIDE_SERVER, else 127.0.0.1:50051
  double timeout = 30.0;  // s, per call
  bool json = false;
};

class Connection {
 public:
  explicit Connection(const GlobalOptions& options);
  v1::LandslideService::Stub& stub() { return *stub_; }
  // A context with the deadline and, when $LANDSLIDE_TOKEN or $LANDSLIDE_TOKEN_FILE is set,
  // the bearer token (never taken from argv, so it stays out of `ps` and shell history).
  std::unique_ptr<grpc::ClientContext> context() const;
  // For streams that last as long as a job: the token, no deadline.
  std::unique_ptr<grpc::ClientContext> stream_context() const;

 private:
  GlobalOptions options_;
  std::string token_;
  std::unique_ptr<v1::LandslideService::Stub> stub_;
};

std::string resolve_server(const std::string& flag);

// Prints "landslide: <what>: <status message>" on stderr (and, for an invalid scenario, the
// validation report carried in the status details) and returns the exit code.
int report_rpc_error(const std::string& what, const grpc::Status& status);

}  // namespace landslide::cli
