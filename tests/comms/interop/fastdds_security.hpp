// DDS Security for the Fast DDS peers: the six files a brick's `security:` block names, as command
// line options and as the participant properties of Fast DDS's builtin plugins.
//
//   sfc::interop::SecurityFiles files;
//   CLI::Option_group* group = files.add_options(app);   // after app.parse(): files.check(group)
//   if (files.enabled()) files.apply(participant_qos);
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace sfc::interop {

struct SecurityFiles {
  std::string identity_ca, identity_certificate, private_key, permissions_ca, governance, permissions;

  bool enabled() const { return !identity_ca.empty(); }

  CLI::Option_group* add_options(CLI::App& app) {
    auto* group = app.add_option_group("DDS Security", "all six files, or none");
    group->add_option("--identity-ca", identity_ca, "PEM certificate of the identity CA")->check(CLI::ExistingFile);
    group->add_option("--identity-cert", identity_certificate, "this participant's PEM identity certificate")
        ->check(CLI::ExistingFile);
    group->add_option("--private-key", private_key, "the PEM private key of --identity-cert")->check(CLI::ExistingFile);
    group->add_option("--permissions-ca", permissions_ca, "PEM certificate of the permissions CA")
        ->check(CLI::ExistingFile);
    group->add_option("--governance", governance, "S/MIME-signed governance document")->check(CLI::ExistingFile);
    group->add_option("--permissions", permissions, "S/MIME-signed permissions document")->check(CLI::ExistingFile);
    return group;
  }

  // Throws CLI::ValidationError unless all six or none were given.
  static void check(const CLI::Option_group* group) {
    const std::size_t given = group->count_all();
    if (given != 0 && given != 6) throw CLI::ValidationError("DDS Security", "give all six files or none");
  }

  // Fast DDS 2.9 wants each file as a file:// URI of an absolute path (it refuses a bare `file:`).
  void apply(eprosima::fastdds::dds::DomainParticipantQos& qos) const {
    auto& props = qos.properties().properties();
    auto uri = [](const std::string& path) { return "file://" + std::filesystem::absolute(path).string(); };
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(identity_ca));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(identity_certificate));
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(private_key));
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(permissions_ca));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(governance));
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(permissions));
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
};

}  // namespace sfc::interop
