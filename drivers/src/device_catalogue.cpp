#include "lauv/drivers/device_catalogue.hpp"

namespace lauv::drivers {

const char* stream_name(StreamId id) noexcept {
  const char* name = "";
  std::size_t i = 0;
  for_each_type(Streams{}, [&]<class S>(std::type_identity<S>) {
    if (i++ == id)
      name = S::name;
  });
  return name;
}

}  // namespace lauv::drivers
