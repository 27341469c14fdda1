// The IPPC server's XML messages, as the client parses them: one message parsed whole, and
// the same bytes arriving in pieces through the stream reader, which must agree with it.
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <vector>

#include "fuzz_input.h"
#include "nidplan/ippc/xml.h"

namespace xml = nidplan::ippc::xml;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = nidplan::fuzz::text(data, size);
  std::optional<xml::Element> whole;
  nidplan::fuzz::expectOnlyInputErrors([&] { whole = xml::parse(input, "fuzz.xml"); });

  // Pieces of 1 to 13 bytes, and the scan for an element's end on from the first byte
  // (parse_every_piece 0), so that short inputs reach it too.
  std::vector<xml::Element> streamed;
  bool completed = false;
  nidplan::fuzz::expectOnlyInputErrors([&] {
    xml::StreamReader reader("fuzz.xml", 16u << 20, 0);
    const std::size_t piece = 1 + size % 13;
    for (std::size_t at = 0; at < size; at += piece) {
      reader.feed(input.data() + at, std::min(piece, size - at));
      while (std::optional<xml::Element> e = reader.next())
        streamed.push_back(std::move(*e));
    }
    completed = true;  // no error
  });
  // A message that parses whole comes out of the stream as that one element.
  if (whole && (!completed || streamed.size() != 1 || streamed.front() != *whole)) {
    std::fprintf(stderr, "fuzz: the stream reader disagrees with parse()\n");
    std::abort();
  }
  return 0;
}
