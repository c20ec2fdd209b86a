// A report as the spool stored it before format version 2 (which appended the parts' primitive
// and details and the report's inspection): the bytes the version-1 encoder wrote, kept as it
// wrote them, and the value they decode to today.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sample_reports.hpp"

namespace sfc::test {

// sfc::idl::encode(test::sample_report(7, 2)) by the version-1 encoder: 384 bytes.
inline std::vector<std::uint8_t> version1_report_record() {
  const std::string hex =
      "53464352010001000b00000072616e67657233642d30310700000000000000ef"
      "0300000000000007002a36fe9c97170c00000076656869636c652d5859313206"
      "000000706173732d37070000000000003f9a9999999999b93f9a9999999999c9"
      "bf333333333333d33f0000000000000000000000000000f03f00000000000000"
      "000000000000000000000080bf666666bfcdcc4cbf333333bf9a9919bf000000"
      "bfccccccbe9a9999becccc4cbec8ccccbd00000000d0cccc3dd0cc4c3e9c9999"
      "3ecccccc3e17b7d13817b7513951499d3917b7d1396e12033a51491d3a348037"
      "3a17b7513afaed6b3a6e12833ae02d903a51499d3ac364aa3a3480b73aa69bc4"
      "3a02000000010000000000110022003300440055006600770088009900aa00bb"
      "00cc00dd00ee006f12033ba69bc43aa69bc43bec51783f8813000002000000e8"
      "03f9030a041b042c043d044e045f04700481049204a304b404c504d6046f1283"
      "3ba69bc43aa69bc43bec51783f891300000300000007000000445241434f0202";
  std::vector<std::uint8_t> bytes(hex.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
  return bytes;
}

// What it decodes to: sample_report(7, 2) with the fields version 1 did not have at their defaults.
inline idl::SuperquadricReport version1_report() {
  idl::SuperquadricReport r = sample_report(7, 2);
  for (auto& p : r.parts) p = {p.label, p.codes, p.residual, p.point_count};
  r.inspection = {};
  return r;
}

}  // namespace sfc::test
