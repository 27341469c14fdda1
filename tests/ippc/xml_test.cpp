// The protocol's XML: parsing the server's messages, writing compact client messages, round
// trips, malformed input, and reading a stream that arrives in arbitrary pieces.

#include "nidplan/ippc/xml.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "nidplan/util/atomic_file.h"

namespace {

using nidplan::ippc::xml::Element;
using nidplan::ippc::xml::parse;
using nidplan::ippc::xml::StreamReader;
using nidplan::ippc::xml::write;

std::string parseError(const std::string& text) {
  try {
    parse(text);
  } catch (const nidplan::util::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IppcXml, ReadsASessionInit) {
  const Element e = parse(
      "<session-init><sessionID>1</sessionID><setting><rounds>30</rounds><allowed-time>900000"
      "</allowed-time><allowed-turns>100</allowed-turns></setting></session-init>\n");
  EXPECT_EQ(e.name, "session-init");
  EXPECT_EQ(e.childText("sessionID"), "1");
  ASSERT_NE(e.child("setting"), nullptr);
  EXPECT_EQ(e.child("setting")->childText("rounds"), "30");
  EXPECT_EQ(e.child("setting")->childText("allowed-time"), "900000");
  EXPECT_EQ(e.child("setting")->childText("allowed-turns"), "100");
  EXPECT_EQ(e.child("nothing"), nullptr);
}

TEST(IppcXml, WritesCompactMessages) {
  Element act("act");
  Element& action = act.add("action");
  action.add("name", "move-car");
  action.add("term", "l-1-1");
  action.add("term", "l-1-2");
  EXPECT_EQ(write(act),
            "<act><action><name>move-car</name><term>l-1-1</term><term>l-1-2</term></action>"
            "</act>");
  EXPECT_EQ(write(Element("done")), "<done/>");
  EXPECT_EQ(write(Element("round-request")), "<round-request/>");
}

TEST(IppcXml, SelfClosingTagsAndAttributes) {
  const Element e = parse("<state><is-goal/><a x=\"1\" y='two'/><b></b></state>");
  ASSERT_EQ(e.children.size(), 3u);
  EXPECT_EQ(e.children[0].name, "is-goal");
  EXPECT_TRUE(e.children[0].children.empty());
  ASSERT_NE(e.children[1].attribute("x"), nullptr);
  EXPECT_EQ(*e.children[1].attribute("x"), "1");
  EXPECT_EQ(*e.children[1].attribute("y"), "two");
  EXPECT_EQ(e.children[1].attribute("z"), nullptr);
  EXPECT_EQ(e.children[2].name, "b");
  EXPECT_EQ(write(e), "<state><is-goal/><a x=\"1\" y=\"two\"/><b/></state>");
}

TEST(IppcXml, EntitiesAreDecodedAndEscaped) {
  const Element e = parse("<t>&lt;a&gt; &amp; &quot;b&quot; &apos;c&apos; &#65;&#x42;&#xe9;</t>");
  EXPECT_EQ(e.text, "<a> & \"b\" 'c' AB\xC3\xA9");
  EXPECT_EQ(write(Element("t", "<&>\"'")), "<t>&lt;&amp;&gt;&quot;&apos;</t>");
}

TEST(IppcXml, RoundTrips) {
  Element e("end-round");
  e.add("sessionID", "1");
  Element& s = e.add("state");
  s.add("is-goal");
  Element& atom = s.add("atom");
  atom.add("predicate", "vehicle-at");
  atom.add("term", "l-1-3");
  Element& f = s.add("fluent");
  f.add("function", "reward");
  f.add("value", "5/2");
  e.add("goal-reached");
  e.add("note", "a < b && c > \"d\" 'e'");
  e.attributes.emplace_back("kind", "x&y");
  EXPECT_EQ(parse(write(e)), e);
  const std::string text = write(e);
  EXPECT_EQ(write(parse(text)), text);
}

TEST(IppcXml, CommentsAndDeclarationsAreSkipped) {
  const Element e = parse("<?xml version=\"1.0\"?>\n<!-- hi --><a><!-- x --><b>1</b></a>\n");
  EXPECT_EQ(write(e), "<a><b>1</b></a>");
}

// "<!-->" opens a comment and "<?>" an instruction; neither closes itself, in parse() as in the
// stream reader (fuzz_ippc_xml found the two disagreeing on
// tests/data/ippc_xml/stream_reader_disagrees_on_comment.xml).
TEST(IppcXml, AnOpeningDoesNotCloseItself) {
  EXPECT_EQ(write(parse("<a><!--><b>1</b>--><c/></a>")), "<a><c/></a>");
  EXPECT_EQ(write(parse("<a><?><b>1</b>?><c/></a>")), "<a><c/></a>");
  // the fuzzer's input: its "<!-->" is never closed, so parse() refuses it and the stream
  // reader waits for the rest
  const std::string text = nidplan::util::readFile(
      std::string(NIDPLAN_TEST_DATA) + "/ippc_xml/stream_reader_disagrees_on_comment.xml");
  EXPECT_THROW(parse(text), nidplan::util::InputError);
  StreamReader r("s");
  r.feed(text);
  EXPECT_FALSE(r.next().has_value());
  EXPECT_TRUE(r.hasPartial());
}

TEST(IppcXml, MalformedTextIsAnErrorWithItsPlace) {
  EXPECT_EQ(parseError("<a><b></a></b>"),
            "xml:1:7: malformed XML: expected </b> (opened at 1:4), found </a>");
  EXPECT_EQ(parseError("<a>"), "xml:1:4: malformed XML: unexpected end of the text");
  EXPECT_EQ(parseError("<a>x &foo; y</a>"), "xml:1:6: malformed XML: unknown entity &foo;");
  EXPECT_EQ(parseError("<a>fish & chips</a>"),
            "xml:1:9: malformed XML: '&' that does not start an entity (write &amp;)");
  EXPECT_EQ(parseError("<a>&#0;</a>"), "xml:1:4: malformed XML: bad character reference &#0;");
  EXPECT_EQ(parseError("hello<a/>"), "xml:1:1: malformed XML: text outside an element");
  EXPECT_EQ(parseError("<a/><b/>"), "xml:1:5: malformed XML: a second top-level element");
  EXPECT_EQ(parseError("<a x=1/>"), "xml:1:6: malformed XML: expected a quoted attribute value");
  EXPECT_EQ(parseError("<a x='1' x='2'/>"),
            "xml:1:15: malformed XML: attribute 'x' repeated in <a>");
  EXPECT_EQ(parseError("<a x='<'/>"), "xml:1:7: malformed XML: '<' in an attribute value");
  EXPECT_EQ(parseError("<1a/>"), "xml:1:2: malformed XML: expected an element name, found '1'");
  EXPECT_EQ(parseError("<!DOCTYPE a><a/>"),
            "xml:1:1: malformed XML: DTDs and CDATA sections are not supported");
  EXPECT_EQ(parseError("\n\n  <a>\n</b>"),
            "xml:4:1: malformed XML: expected </a> (opened at 3:3), found </b>");
  EXPECT_EQ(parseError(""), "xml:1:1: malformed XML: no element");
  std::string deep;
  for (int i = 0; i < 100; ++i)
    deep += "<d>";
  EXPECT_EQ(parseError(deep), "xml:1:193: malformed XML: elements nested more than 64 deep");
}

TEST(IppcXml, StreamReaderWaitsForWholeElementsSplitAnywhere) {
  const std::string stream =
      "<round-init><round>1</round></round-init>\n<state><atom><predicate>p&amp;q</predicate>"
      "<term a='1>2' b=\"/>\">a</term><!-- </state> --><?pi ?></atom><is-goal/></state>\n"
      "<end-round><turns-used>8</turns-used></end-round>\n";
  // one byte at a time: an element comes out exactly when its last '>' arrives, whether each
  // piece is parsed (short messages) or the end is found by the scan first (long ones)
  for (const std::size_t parse_every_piece : {std::size_t{64} << 10, std::size_t{0}}) {
    StreamReader r("s", 16u << 20, parse_every_piece);
    std::vector<std::string> got;
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < stream.size(); ++i) {
      r.feed(&stream[i], 1);
      while (auto e = r.next()) {
        got.push_back(write(*e));
        at.push_back(i);
      }
    }
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0], "<round-init><round>1</round></round-init>");
    EXPECT_EQ(got[1],
              "<state><atom><predicate>p&amp;q</predicate><term a=\"1&gt;2\" "
              "b=\"/&gt;\">a</term></atom><is-goal/></state>");
    EXPECT_EQ(got[2], "<end-round><turns-used>8</turns-used></end-round>");
    EXPECT_EQ(at[0], stream.find("</round-init>") + 12);
    EXPECT_EQ(at[1], stream.find("</state>\n") + 7);
    EXPECT_EQ(at[2], stream.find("</end-round>") + 11);
    EXPECT_FALSE(r.hasPartial());
    EXPECT_FALSE(r.next().has_value());
  }
}

TEST(IppcXml, StreamReaderTakesSeveralElementsFromOnePiece) {
  StreamReader r("s");
  r.feed("<a>1</a>\n<b/>\n<c>");
  auto a = r.next();
  auto b = r.next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->trimmedText(), "1");
  EXPECT_EQ(b->name, "b");
  EXPECT_FALSE(r.next().has_value());
  EXPECT_TRUE(r.hasPartial());
  r.feed("x</c>");
  auto c = r.next();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->text, "x");
}

TEST(IppcXml, StreamReaderErrorsCarryTheLineInTheStream) {
  StreamReader r("127.0.0.1:5000");
  r.feed("<a/>\n<b/>\n<c></d>\n");
  EXPECT_TRUE(r.next().has_value());
  EXPECT_TRUE(r.next().has_value());
  try {
    r.next();
    FAIL() << "no error";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "127.0.0.1:5000:3:4: malformed XML: expected </c> (opened at 3:1), found </d>");
  }
}

TEST(IppcXml, StreamReaderBoundsTheSizeOfAnElement) {
  StreamReader r("s", 16);
  r.feed("<a><b>0123456789abcdef");
  EXPECT_THROW(r.next(), nidplan::util::InputError);
  StreamReader text("s");
  text.feed("junk");
  EXPECT_THROW(text.next(), nidplan::util::InputError);
}

// A message of `atoms` atoms with the markup that could fool a scan for its end: '>' and "/>"
// inside attribute values, a comment holding "</state>", a processing instruction, entities.
std::string largeState(int atoms) {
  std::string m = "<state note=\"a > b /> c\" other='/state>'>";
  for (int i = 0; i < atoms; ++i)
    m += "<atom><predicate>on</predicate><term>b" + std::to_string(i) +
         "</term><!-- </state> -- > --><?pi </state>?><term k='x/>y'>&lt;t&gt;</term></atom>";
  m += "<is-goal/></state>";
  return m;
}

TEST(IppcXml, StreamReaderReadsALargeMessageInPiecesOnceItIsWhole) {
  const std::string big = largeState(8000);  // about 1 MiB
  ASSERT_GT(big.size(), 512u << 10);
  const std::string stream = big + "\n<end-round/>\n" + big;
  StreamReader r("s");
  std::vector<std::string> got;
  const std::size_t piece = 8192;
  std::size_t pieces = 0;
  for (std::size_t at = 0; at < stream.size(); at += piece, ++pieces) {
    r.feed(stream.data() + at, std::min(piece, stream.size() - at));
    while (auto e = r.next())
      got.push_back(write(*e));
  }
  const std::string expected = write(nidplan::ippc::xml::parse(big));
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], expected);
  EXPECT_EQ(got[1], "<end-round/>");
  EXPECT_EQ(got[2], expected);
  EXPECT_FALSE(r.hasPartial());
  // Parsed on the pieces of its first 64 KiB, then once at each end: not on all ~260 pieces.
  EXPECT_LT(r.parses(), 2 * (64u << 10) / piece + 6);
  EXPECT_GT(pieces, 200u);
}

TEST(IppcXml, StreamReaderReportsAnErrorInALargeMessageWithoutWaitingForItsEnd) {
  // a stray '<' in an attribute value past the first 64 KiB of a message whose end never comes
  std::string m = largeState(2000);
  const std::size_t bad = m.find("<atom>", m.size() / 2);
  ASSERT_GT(bad, 64u << 10);
  m.insert(bad, "<x a='<'>");
  StreamReader r("s");
  bool failed = false;
  for (std::size_t at = 0; at < bad + 4096 && !failed; at += 4096) {
    r.feed(m.data() + at, 4096);
    try {
      r.next();
    } catch (const nidplan::util::InputError& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find("'<' in an attribute value"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(failed);
}

}  // namespace
