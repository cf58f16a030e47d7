#include "antisway/version.hpp"

namespace antisway {

const char* version() noexcept { return ANTISWAY_VERSION_STRING; }

}  // namespace antisway
