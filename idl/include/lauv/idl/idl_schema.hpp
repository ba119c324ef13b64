// The text of every lauvsim IDL file (preprocessor lines removed), as one
// self-contained OMG IDL definition of all the message types: the schema a
// recording stores next to the CDR bytes (encoding "omgidl").
#pragma once

#include <string_view>

namespace lauv::idl {

std::string_view schema_text() noexcept;

}  // namespace lauv::idl
