// constant/demCloudProperties species: Table 1 values read back exactly;
// impossible values stop with an error naming keyword, value and range.
#include "../demFoamTestSupport.H"
#include "demSpeciesDict.H"

using namespace Foam;

namespace
{

std::string speciesError(const std::string& entries)
{
    const dictionary d = demTest::dictFromString
    (
        "species { N3 { diameter 3.3e-3; density 1140; E 5e4; nu 0.46; "
        "e 0.77; mu 0.4; " + entries + " } }"
    );
    return demTest::fatalMessage([&] { readDemSpeciesList(d); });
}

} // End anonymous namespace


TEST(demSpeciesDict, readsTable1Species)
{
    const dictionary d = demTest::dictFromString
    (
        "species { N6 { diameter 6.4e-3; density 1140; E 5e4; nu 0.46; e 0.78; mu 0.4; }"
        " A3 { diameterRange (3.0e-3 3.6e-3); density 3600; E 5e4; nu 0.46;"
        " e 0.82; mu 0.4; kn 120; } }"
    );
    const auto s = readDemSpeciesList(d);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].name, "N6");
    EXPECT_DOUBLE_EQ(s[0].diameter, 6.4e-3);
    EXPECT_DOUBLE_EQ(s[0].restitution, 0.78);
    EXPECT_FALSE(s[0].kn.has_value());
    EXPECT_EQ(s[1].name, "A3");
    EXPECT_DOUBLE_EQ(s[1].dMin(), 3.0e-3);
    EXPECT_DOUBLE_EQ(s[1].dMax(), 3.6e-3);
    EXPECT_DOUBLE_EQ(s[1].density, 3600);
    ASSERT_TRUE(s[1].kn.has_value());
    EXPECT_DOUBLE_EQ(*s[1].kn, 120);
}


TEST(demSpeciesDict, impossibleValuesNameTheKeyword)
{
    struct badCase { const char* override; const char* keyword; };
    // Later entries of a dictionary replace earlier ones of the same keyword
    for (const badCase& b :
    {
        badCase{"diameter -1e-3;", "diameter"},
        badCase{"diameter 0;", "diameter"},
        badCase{"density 0;", "density"},
        badCase{"E -5;", "E"},
        badCase{"e 1.5;", "e"},
        badCase{"e 0;", "e"},
        badCase{"nu 0.5;", "nu"},
        badCase{"nu -1;", "nu"},
        badCase{"mu -0.1;", "mu"},
        badCase{"kn 0;", "kn"},
    })
    {
        const std::string msg = speciesError(b.override);
        EXPECT_FALSE(msg.empty()) << b.override << " was accepted";
        EXPECT_NE(msg.find(b.keyword), std::string::npos)
            << b.override << ": " << msg;
        EXPECT_NE(msg.find("N3"), std::string::npos) << msg;
    }
}


TEST(demSpeciesDict, missingKeywordIsAFatalError)
{
    const dictionary d = demTest::dictFromString
    (
        "species { N3 { diameter 3.3e-3; E 5e4; nu 0.46; e 0.77; mu 0.4; } }"
    );
    const std::string msg = demTest::fatalMessage([&] { readDemSpeciesList(d); });
    EXPECT_NE(msg.find("density"), std::string::npos) << msg;
}
