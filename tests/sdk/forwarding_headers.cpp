// A third party's use of the installed headers that are not part of the SDK and are kept for one
// more version (columba/text_file.hpp, columba/sibling_library.hpp): it compiles, with a note
// that says so, links against the installed libcolumba, and runs.

#include <columba/sibling_library.hpp>
#include <columba/text_file.hpp>

int main() {
  const bool answered = !columba::framework_folder().empty() && !columba::reason_of(0).empty();
  return answered ? 0 : 1;
}
