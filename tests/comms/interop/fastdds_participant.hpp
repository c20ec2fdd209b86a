// The domain participant of a Fast DDS peer: the QoS of a participant profile from an XML file
// (fastdds-loopback.xml) or Fast DDS's defaults, with DDS Security when its files are given.
//
//   fdds::DomainParticipant* p = sfc::interop::create_participant("my_peer", domain, file, "sfc_loopback");
//   if (p == nullptr) return 2;   // why was printed
#pragma once

#include <filesystem>
#include <iostream>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "fastdds_security.hpp"

namespace sfc::interop {

// nullptr, after a message on stderr starting with `program`, when the profile file is missing or
// unreadable, has no such profile, or Fast DDS refuses the participant.
inline eprosima::fastdds::dds::DomainParticipant* create_participant(const char* program, int domain,
                                                                     const std::string& profile_file,
                                                                     const std::string& profile_name,
                                                                     const SecurityFiles* security = nullptr) {
  namespace fdds = eprosima::fastdds::dds;
  using eprosima::fastrtps::types::ReturnCode_t;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  if (!profile_file.empty()) {
    if (!std::filesystem::exists(profile_file)) {
      std::cerr << program << ": --profile " << profile_file << ": no such file\n";
      return nullptr;
    }
    if (factory->load_XML_profiles_file(profile_file) != ReturnCode_t::RETCODE_OK ||
        factory->get_participant_qos_from_profile(profile_name, qos) != ReturnCode_t::RETCODE_OK) {
      std::cerr << program << ": --profile " << profile_file << ": Fast DDS could not load it or its profile '"
                << profile_name << "' (its log above says why)\n";
      return nullptr;
    }
  }
  if (security != nullptr && security->enabled()) security->apply(qos);
  fdds::DomainParticipant* participant = factory->create_participant(domain, qos);
  if (participant == nullptr)
    std::cerr << program << ": cannot create a participant on domain " << domain
              << (profile_file.empty() ? "" : " with profile '" + profile_name + "' of " + profile_file)
              << (security != nullptr && security->enabled() ? " with DDS Security (its log above says why)" : "")
              << "\n";
  return participant;
}

}  // namespace sfc::interop
