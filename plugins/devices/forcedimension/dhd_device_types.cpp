#include "dhd_device_types.hpp"

#include <array>

#include "dhd_api.hpp"

namespace haptic::plugins::forcedimension {
namespace {

using namespace dhd;

#define HAPTIC_DHD_TYPE(name) DhdDeviceType{name, #name}
constexpr std::array kTypes{
    HAPTIC_DHD_TYPE(DHD_DEVICE_NONE),          HAPTIC_DHD_TYPE(DHD_DEVICE_OMEGA3),
    HAPTIC_DHD_TYPE(DHD_DEVICE_OMEGA33),       HAPTIC_DHD_TYPE(DHD_DEVICE_OMEGA331),
    HAPTIC_DHD_TYPE(DHD_DEVICE_OMEGA33_LEFT),  HAPTIC_DHD_TYPE(DHD_DEVICE_OMEGA331_LEFT),
    HAPTIC_DHD_TYPE(DHD_DEVICE_FALCON),        HAPTIC_DHD_TYPE(DHD_DEVICE_DELTA3),
    HAPTIC_DHD_TYPE(DHD_DEVICE_DELTA6),        HAPTIC_DHD_TYPE(DHD_DEVICE_CONTROLLER),
    HAPTIC_DHD_TYPE(DHD_DEVICE_CONTROLLER_HR), HAPTIC_DHD_TYPE(DHD_DEVICE_CUSTOM),
    HAPTIC_DHD_TYPE(DHD_DEVICE_SIGMA331),      HAPTIC_DHD_TYPE(DHD_DEVICE_SIGMA331_LEFT),
    HAPTIC_DHD_TYPE(DHD_DEVICE_SIGMA33P),      HAPTIC_DHD_TYPE(DHD_DEVICE_SIGMA33P_LEFT),
    HAPTIC_DHD_TYPE(DHD_DEVICE_LAMBDA331),     HAPTIC_DHD_TYPE(DHD_DEVICE_LAMBDA331_LEFT),
    HAPTIC_DHD_TYPE(DHD_DEVICE_LAMBDA6),       HAPTIC_DHD_TYPE(DHD_DEVICE_LAMBDA6_LEFT),
    HAPTIC_DHD_TYPE(DHD_DEVICE_LAMBDA3),       HAPTIC_DHD_TYPE(DHD_DEVICE_SIGMA3),
};
#undef HAPTIC_DHD_TYPE

}  // namespace

std::span<const DhdDeviceType> dhd_device_types() { return kTypes; }

const char* dhd_device_type_name(int code) noexcept {
  for (const auto& t : kTypes)
    if (t.code == code) return t.name;
  return nullptr;
}

}  // namespace haptic::plugins::forcedimension
