// Fuzz harness: a superquadric report's serialized sample as it arrives from the wire, through the
// report topic's own Cyclone sertype (report_sertype.cpp, report_codec.cpp): the key lookup Cyclone
// does on receipt (find_report_key), the key-only sample, the decode a Reader does (read_report:
// decode_report, then the report format's checks) and the key-only decode. Bad input is a
// MalformedSample; nothing else may escape, and nothing may be read outside the sample. A sample
// that decodes must encode to bytes that decode to the same report.
#include <cstdint>
#include <cstring>
#include <vector>

#include "report_codec.hpp"
#include "report_sertype.hpp"
#include "sfc/dds/endpoint.hpp"
#include "sfc/idl/validation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sfc::dds::detail;
  static ddsi_sertype* const sertype = new_report_sertype();  // never registered with a domain
  // An exact-size copy, so ASan sees any read past the sample's end.
  std::vector<unsigned char> sample(data, data + size);
  const unsigned char* bytes = sample.empty() ? nullptr : sample.data();

  const KeyLocation key = find_report_key(bytes, size);
  if (key.valid && (key.offset > size || key.length > size - key.offset)) __builtin_trap();
  std::string brick_id;
  (void)decode_report_key(bytes, size, brick_id);

  for (ddsi_serdata_kind kind : {SDK_DATA, SDK_KEY}) {
    ddsi_serdata* serdata = report_serdata_from_bytes(sertype, kind, bytes, size);
    if (serdata == nullptr) continue;
    sfc::idl::SuperquadricReport report;
    (void)ddsi_serdata_to_sample(serdata, &report, nullptr, nullptr);
    ddsi_serdata* untyped = ddsi_serdata_to_untyped(serdata);
    if (untyped != nullptr) {
      untyped->type = sertype;
      sfc::idl::SuperquadricReport key_only;
      (void)ddsi_serdata_untyped_to_sample(sertype, untyped, &key_only, nullptr, nullptr);
      ddsi_serdata_unref(untyped);
    }
    if (kind == SDK_DATA) {
      try {
        read_report(*serdata, report);
        std::vector<unsigned char> again(encoded_report_size(report));
        encode_report(report, static_cast<std::uint32_t>(report.parts.size()), again.data());
        sfc::idl::SuperquadricReport back;
        decode_report(again.data(), again.size(), back);
        if (!(back == report)) __builtin_trap();
      } catch (const sfc::idl::MalformedSample&) {
      }
    }
    ddsi_serdata_unref(serdata);
  }
  return 0;
}
