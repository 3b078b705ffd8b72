#pragma once
// The gRPC face of the service: translate, validate, delegate. The job RPCs (SubmitJob,
// GetJob, ...) are answered UNIMPLEMENTED by the generated base class until the job
// service lands; this class serves what needs no job: validation and screening.
#include "landslide/v1/service.grpc.pb.h"
#include "scene/validate.hpp"

namespace landslide::server {

class LandslideService final : public v1::LandslideService::Service {
 public:
  explicit LandslideService(scene::Limits limits) : limits_(limits) {}

  grpc::Status ValidateScenario(grpc::ServerContext* context, const v1::ValidateScenarioRequest* request,
                                v1::ValidationReport* response) override;
  grpc::Status Screen(grpc::ServerContext* context, const v1::ScreenRequest* request,
                      v1::ScreenResponse* response) override;

 private:
  scene::Limits limits_;
};

}  // namespace landslide::server
