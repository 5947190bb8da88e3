#include "columba/error.hpp"

namespace columba {

// Out of line so that Error's vtable and type information live in libcolumba alone.
Error::~Error() = default;

}  // namespace columba
