#include "haptic/errors.hpp"

namespace haptic {
// Out-of-line destructors anchor the type information in the core library,
// so an exception thrown in a plugin is caught as the same type here.
Error::~Error() = default;
SceneError::~SceneError() = default;
PluginError::~PluginError() = default;
DeviceError::~DeviceError() = default;
UnitError::~UnitError() = default;
}  // namespace haptic
