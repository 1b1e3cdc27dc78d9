#include "base/library_versions.h"

#include <Eigen/Core>
#include <sqlite3.h>

namespace davit {

std::string eigenVersion()
{
    return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
           std::to_string(EIGEN_MINOR_VERSION);
}

std::string sqliteVersion()
{
    return sqlite3_libversion();
}

std::string openmpVersion()
{
#ifdef _OPENMP
    return std::to_string(_OPENMP);
#else
    return "none";
#endif
}

} // namespace davit
