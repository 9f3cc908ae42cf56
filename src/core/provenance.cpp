#include "src/core/provenance.hpp"

#include <sundials/sundials_config.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <string>

#include "ftaudit_commit.hpp"

namespace ftaudit {

nlohmann::json provenance_json() {
  nlohmann::json j;
  j["tool"] = "ftaudit";
  j["version"] = "0.1.0";
  j["commit"] = FTAUDIT_GIT_COMMIT;
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("gcc ") + __VERSION__;
#else
  j["compiler"] = "unknown";
#endif
#ifdef NDEBUG
  j["build_type"] = "release";
#else
  j["build_type"] = "debug";
#endif
  j["libraries"] = {
      {"sundials", SUNDIALS_VERSION},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                    std::to_string(EIGEN_MINOR_VERSION)},
      {"boost", std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                    std::to_string(BOOST_VERSION % 100)},
      {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                            std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
  };
  return j;
}

}  // namespace ftaudit
