#include "planner/common/xml_depth.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/regex.h"

namespace manitour {
namespace {

TEST(XmlDepthTest, CountsNestedElementsOnly) {
  EXPECT_EQ(XmlNestingDepth(""), 0);
  EXPECT_EQ(XmlNestingDepth("<robot/>"), 1);
  EXPECT_EQ(XmlNestingDepth("<?xml version=\"1.0\"?><robot><link><visual/></link></robot>"), 3);
  // Comments, CDATA, declarations and '>' inside quoted attributes do not nest.
  EXPECT_EQ(XmlNestingDepth(
                "<r><!-- <a><b><c> --><![CDATA[<x><y>]]><!DOCTYPE r><l a=\"1>2\" b='<q>'/></r>"),
            2);
  EXPECT_EQ(XmlNestingDepth("<a><b></b><b><c/></b></a>"), 3);
}

TEST(XmlDepthTest, DeepDocumentIsRefusedWithoutRecursion) {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(XmlNestingDepth(deep), 100000);
  testing::ExpectInputError([&] { CheckXmlNesting(deep, "deep.urdf"); },
                            "^deep\\.urdf: XML elements nested 100000 deep, more than the 256 a "
                            "robot description may have$");
  EXPECT_NO_THROW(CheckXmlNesting("<robot><link/></robot>", "ok.urdf"));
}

}  // namespace
}  // namespace manitour
