#include "pogo/security/documents.hpp"

#include <ctime>
#include <stdexcept>

namespace pogo::security {

namespace {

constexpr const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string topics(const char* element, const std::vector<std::string>& names) {
  if (names.empty()) return "";
  std::string xml = std::string("        <") + element + "><topics>";
  for (const auto& n : names) xml += "<topic>" + escaped(n) + "</topic>";
  return xml + "</topics></" + element + ">\n";
}

}  // namespace

std::string governance_xml() {
  return std::string(
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<!-- The PogoDrone graph's governance, made by `pogo security init`: nothing in clear. -->\n"
             "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
             "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
             "  <domain_access_rules>\n"
             "    <domain_rule>\n"
             "      ") +
         kDomains +
         "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string document_time(long long seconds_since_epoch) {
  if (seconds_since_epoch < 0 || seconds_since_epoch > 253402300799LL) {
    throw std::invalid_argument("a permissions validity must be within the years 1970 to 9999");
  }
  const std::time_t t = static_cast<std::time_t>(seconds_since_epoch);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string permissions_xml(const Role& role, const std::string& subject, const Validity& validity) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- " + escaped(role.identity) + ": " + escaped(role.what) + " (made by `pogo security init`) -->\n"
      "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
      "  <permissions>\n"
      "    <grant name=\"" + escaped(role.identity) + "\">\n"
      "      <subject_name>" + escaped(subject) + "</subject_name>\n"
      "      <validity><not_before>" + validity.not_before + "</not_before><not_after>" + validity.not_after +
      "</not_after></validity>\n";
  if (!role.deny_publish.empty()) {
    xml += std::string("      <deny_rule>\n        ") + kDomains + "\n" + topics("publish", role.deny_publish) + "      </deny_rule>\n";
  }
  xml += std::string("      <allow_rule>\n        ") + kDomains + "\n" + topics("publish", role.publish) +
         topics("subscribe", role.subscribe) + "      </allow_rule>\n";
  xml += "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return xml;
}

}  // namespace pogo::security
