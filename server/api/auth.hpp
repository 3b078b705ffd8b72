#pragma once
// Bearer-token authentication (checked in each handler: with insecure credentials gRPC's
// AuthMetadataProcessor does not run). Tokens are compared by their SHA-256, as configured.
#include <grpcpp/grpcpp.h>

#include <map>
#include <optional>

#include "config/daemon_config.hpp"
#include "jobs/job_manager.hpp"

namespace landslide::server {

class Authenticator {
 public:
  explicit Authenticator(const std::vector<UserEntry>& users);

  // The caller, or UNAUTHENTICATED. Without configured users every caller is "local".
  std::optional<Caller> authenticate(const grpc::ServerContext& context, grpc::Status& refusal) const;

 private:
  std::map<std::string, Caller> by_hash_;
};

}  // namespace landslide::server
