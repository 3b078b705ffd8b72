#pragma once
// landslide.v1.ScreenRequest <-> screening::SlideImpact / Screening.
#include <string>
#include <vector>

#include "landslide/v1/service.pb.h"
#include "screening/heller_hager.hpp"

namespace landslide::server {

// Applies the documented defaults (density 1620, width 1, porosity 0.35, ρ_w 1000).
screening::SlideImpact to_impact(const v1::ScreenRequest& request);
v1::ScreenResponse to_proto(const screening::Screening& s);

}  // namespace landslide::server
