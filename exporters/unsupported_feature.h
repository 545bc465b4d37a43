// What an exporter throws when a scene uses a feature its renderer cannot reproduce exactly: the
// message names the feature and the object, light or material that uses it.
#pragma once

#include <stdexcept>
#include <string>

namespace cc {

class UnsupportedFeature : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A scene name as the messages quote it.
inline std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

}  // namespace cc
