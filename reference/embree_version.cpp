#include <embree3/rtcore.h>

#include "reference/system_info.h"

namespace ssao {

std::string embree_version() {
    RTCDevice device = rtcNewDevice("verbose=0");
    const long long v = device ? rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION) : 0;
    if (device) {
        rtcReleaseDevice(device);
    }
    return std::to_string(v / 10000) + "." + std::to_string((v / 100) % 100) + "." +
           std::to_string(v % 100);
}

} // namespace ssao
