#include "ptdoe/doe/version.hpp"

#include <H5public.h>
#include <gsl/gsl_version.h>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ptdoe/build_info.hpp"
#include "ptdoe/version.hpp"

namespace ptdoe::doe {

std::string version_text() {
  unsigned hdf5_major = 0, hdf5_minor = 0, hdf5_release = 0;
  H5get_libversion(&hdf5_major, &hdf5_minor, &hdf5_release);
#if defined(__clang__)
  const std::string compiler = fmt::format("clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  const std::string compiler = fmt::format("GCC {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  const std::string compiler = "an unknown compiler";
#endif
  return fmt::format(
      "doe (ptdoe) {}\n"
      "commit {}\n"
      "built {} with {}, C++{}, {}\n"
      "libraries: HDF5 {}.{}.{} (built against {}.{}.{}), Eigen {}.{}.{}, GSL {}, Boost {}.{}.{}, fmt {}.{}.{}, nlohmann_json {}.{}.{}\n",
      kVersion, kCommit, __DATE__, compiler, __cplusplus / 100 % 100,
#ifdef NDEBUG
      "optimised",
#else
      "with assertions (debug)",
#endif
      hdf5_major, hdf5_minor, hdf5_release, H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, GSL_VERSION,
      BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000, BOOST_VERSION % 100, FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
      FMT_VERSION % 100, NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

}  // namespace ptdoe::doe
