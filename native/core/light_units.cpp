#include "core/light_units.h"

#include <numbers>

namespace assm {

double area_light_radiance(double power_w, double area_m2) {
  return area_m2 > 0.0 ? 0.25 * power_w / area_m2 : 0.0;
}

double point_light_intensity(double power_w) {
  return power_w / (4.0 * std::numbers::pi);
}

double sun_irradiance(double strength) { return strength; }

}  // namespace assm
