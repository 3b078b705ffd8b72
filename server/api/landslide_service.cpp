#include "api/landslide_service.hpp"

#include <spdlog/spdlog.h>

#include "api/screen_request.hpp"
#include "scenefile/translate.hpp"

namespace landslide::server {

grpc::Status LandslideService::ValidateScenario(grpc::ServerContext*, const v1::ValidateScenarioRequest* request,
                                                v1::ValidationReport* response) {
  *response = scenefile::validate_scenario(request->scenario(), limits_);
  spdlog::info("event=validate scenario={} valid={} issues={} particles={}", request->scenario().name(),
               response->valid(), response->issues_size(), response->estimate().total_particles());
  return grpc::Status::OK;
}

grpc::Status LandslideService::Screen(grpc::ServerContext*, const v1::ScreenRequest* request,
                                      v1::ScreenResponse* response) {
  const auto impact = to_impact(*request);
  const auto problems = screening::check_inputs(impact);
  if (!problems.empty()) {
    std::string message;
    for (const auto& p : problems) message += (message.empty() ? "" : "; ") + p;
    spdlog::info("event=screen_rejected reason=\"{}\"", message);
    return {grpc::StatusCode::INVALID_ARGUMENT, message};
  }
  *response = to_proto(screening::screen(impact));
  spdlog::info("event=screen P={:.3f} a_M={:.4f} inside_validity={}", response->impulse_product(),
               response->max_amplitude(), response->inside_validity());
  return grpc::Status::OK;
}

}  // namespace landslide::server
