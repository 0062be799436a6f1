#pragma once
// Blender light power to emitted radiance, exactly as Cycles 3.4 converts it
// (intern/cycles/kernel/light: area eval_fac = 0.25 / area; point and spot
// radiant intensity = P / (4 pi); sun strength is irradiance in W/m^2).
// Checked against Cycles renders in tests/blender/test_cycles_units.py.

namespace assm {

// Radiance (W / m^2 / sr) of an area light of power `power_w` (colour
// multiplies it) and emitting area `area_m2`. Zero area has no radiance.
double area_light_radiance(double power_w, double area_m2);

// Radiant intensity (W / sr) of a point or spot light of power `power_w`.
double point_light_intensity(double power_w);

// Irradiance (W / m^2) on a surface facing a sun light of strength `strength`.
double sun_irradiance(double strength);

}  // namespace assm
