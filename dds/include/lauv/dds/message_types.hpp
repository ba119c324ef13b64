// Which Cyclone topic descriptor and IDL name belong to each generated
// message type (lauv::idl::MessageType, generated from the IDL files), so
// that Writer<T> and Reader<T> need nothing else. The generated types (idl/)
// are plain C structs with fixed-size members: they cross threads through
// SPSC queues and are written to DDS as they are.
#pragma once

#include "lauv/idl/message_types.hpp"

namespace lauv::dds {

using idl::MessageType;

}  // namespace lauv::dds
