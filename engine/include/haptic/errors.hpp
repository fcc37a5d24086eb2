#pragma once
// The engine's error types. Every message names the file, key or component it
// is about, so a user can act on it without reading the source.
#include <stdexcept>
#include <string>

#include <boost/config.hpp>

namespace haptic {

class BOOST_SYMBOL_VISIBLE Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

// A scene, profile or override that cannot be used as written.
class BOOST_SYMBOL_VISIBLE SceneError : public Error {
 public:
  using Error::Error;
  ~SceneError() override;
};

// A plugin that cannot be found, loaded or configured.
class BOOST_SYMBOL_VISIBLE PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

// A device that failed to open, calibrate or keep running.
class BOOST_SYMBOL_VISIBLE DeviceError : public Error {
 public:
  using Error::Error;
  ~DeviceError() override;
};

// A quantity or unit string that cannot be parsed or has the wrong dimension.
class BOOST_SYMBOL_VISIBLE UnitError : public Error {
 public:
  using Error::Error;
  ~UnitError() override;
};

}  // namespace haptic
