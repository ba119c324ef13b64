// docs/topics.md, docs/drivers.md and docs/faults.md describe the catalogue:
// every topic has its row (name and IDL type), every device its section and
// its fault fields' row. A device added to the catalogue
// (drivers/device_catalogue.hpp) fails here until it is documented.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lauv/drivers/fault_targets.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv {
namespace {

std::string doc(const char* name) {
  std::ifstream in(std::filesystem::path(LAUV_SOURCE_DIR) / "docs" / name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CatalogueDocs, EveryTopicHasItsRowInTopicsMd) {
  const std::string topics = doc("topics.md");
  ASSERT_FALSE(topics.empty());
  for (const dds::TopicSpec& t : drivers::topic_catalogue()) {
    const std::string row = std::string("| `") + (t.per_vehicle ? "<vehicle>/" : "") + t.name +
                            "` | `" + t.idl_name + "` |";
    EXPECT_NE(topics.find(row), std::string::npos) << "docs/topics.md has no row " << row;
  }
}

TEST(CatalogueDocs, EveryDeviceHasItsSectionInDriversMdAndItsFieldsInTopicsMd) {
  const std::string drivers_md = doc("drivers.md");
  const std::string topics = doc("topics.md");
  drivers::for_each_type(drivers::Devices{}, [&]<class D>(std::type_identity<D>) {
    const std::string c_type = dds::MessageType<typename D::Message>::idl_name;
    const std::string short_type = c_type.substr(c_type.rfind(':') + 1);
    const std::string heading = std::string("(`") + D::name + "`, lauv_msg_" + short_type + ")";
    EXPECT_NE(drivers_md.find(heading), std::string::npos)
        << "docs/drivers.md has no section ### ... " << heading;
    EXPECT_NE(topics.find("\n`" + short_type + "`"), std::string::npos)
        << "docs/topics.md has no field table of `" << short_type << "`";
  });
}

TEST(CatalogueDocs, EveryDevicesFaultFieldsAreTheRowOfFaultsMd) {
  const std::string faults = doc("faults.md");
  ASSERT_FALSE(faults.empty());
  drivers::for_each_type(drivers::Devices{}, [&]<class D>(std::type_identity<D>) {
    // "| `depth` | `depth` m, `pressure` Pa |": each field, its length, its unit.
    std::string row = std::string("| `") + D::name + "` | ";
    const drivers::FaultTargets& t =
        drivers::fault_targets(drivers::stream_id<typename D::Message>);
    for (std::size_t i = 0; i < t.fields.size(); ++i) {
      const drivers::FaultField& f = t.fields[i];
      row += (i ? ", `" : "`") + std::string(f.name) +
             (f.count > 1 ? "[" + std::to_string(f.count) + "]" : "") + "`" +
             (*f.unit ? " " + std::string(f.unit) : "");
    }
    row += " |";
    EXPECT_NE(faults.find(row), std::string::npos) << "docs/faults.md has no row\n" << row;
  });
}

}  // namespace
}  // namespace lauv
