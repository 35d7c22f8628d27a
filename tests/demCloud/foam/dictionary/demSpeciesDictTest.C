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
        badCase{"e -0.1;", "e"},
        badCase{"muR -0.2;", "muR"},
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


TEST(demSpeciesDict, contactOptionsAndTheirErrors)
{
    const dictionary good = demTest::dictFromString
    (
        "tangentialDamping no; clipNormalForce yes; rollingModel epsd; "
        "rollingDampingRatio 0.2; wallPairRule species;"
    );
    const dem::contactOptions o = readDemContactOptions(good);
    EXPECT_FALSE(o.tangentialDamping);
    EXPECT_TRUE(o.clipNormalForce);
    EXPECT_EQ(o.rolling, dem::rollingModelType::epsd);
    EXPECT_DOUBLE_EQ(o.rollingDampingRatio, 0.2);
    EXPECT_EQ(o.wallRule, dem::wallPairRule::species);
    // defaults: the earlier behaviour
    const dem::contactOptions d = readDemContactOptions(demTest::dictFromString(""));
    EXPECT_TRUE(d.tangentialDamping);
    EXPECT_FALSE(d.clipNormalForce);
    EXPECT_EQ(d.rolling, dem::rollingModelType::none);
    EXPECT_EQ(d.wallRule, dem::wallPairRule::wall);

    struct badCase { const char* text; const char* keyword; const char* allowed; };
    for (const badCase& b :
    {
        badCase{"rollingModel cone;", "rollingModel", "none | constantTorque | epsd"},
        badCase{"wallPairRule max;", "wallPairRule", "wall | species | mean"},
        badCase{"rollingDampingRatio -1;", "rollingDampingRatio", "[0, inf)"},
    })
    {
        const dictionary bad = demTest::dictFromString(b.text);
        const std::string msg = demTest::fatalMessage([&] { readDemContactOptions(bad); });
        EXPECT_NE(msg.find(b.keyword), std::string::npos) << b.text << ": " << msg;
        EXPECT_NE(msg.find(b.allowed), std::string::npos) << b.text << ": " << msg;
    }
}


TEST(demSpeciesDict, wallPairTableNamesUnknownPairs)
{
    dem::demSpeciesTable table;
    dem::speciesParams s;
    s.name = "N3";
    s.diameter = 3.3e-3;
    s.density = 1140;
    s.youngsModulus = 5e4;
    table.addSpecies(s);
    dem::wallMaterial w;
    w.name = "drum";
    w.rigid = true;
    HashTable<label> mats;
    mats.insert("drum", table.addWallMaterial(w));
    readDemWallPairTable
    (
        demTest::dictFromString("wallPairs { drum-N3 { e 0.4; muR 0.1; } }"), mats, table
    );
    table.build();
    EXPECT_DOUBLE_EQ(table.wallPair(0, 0).e, 0.4);
    EXPECT_DOUBLE_EQ(table.wallPair(0, 0).muR, 0.1);
    const std::string msg = demTest::fatalMessage([&]
    {
        readDemWallPairTable
        (
            demTest::dictFromString("wallPairs { drum-N6 { e 0.4; } }"), mats, table
        );
    });
    EXPECT_NE(msg.find("drum-N6"), std::string::npos) << msg;
    // a misspelt override would leave the mixing rule in place without a word
    const std::string typo = demTest::fatalMessage([&]
    {
        readDemWallPairTable
        (
            demTest::dictFromString("wallPairs { drum-N3 { muRR 0.1; } }"), mats, table
        );
    });
    EXPECT_NE(typo.find("Wall pair drum-N3: unknown keyword 'muRR' (did you mean 'muR'?); "
        "valid keywords: e mu muR kn"), std::string::npos) << typo;
    EXPECT_NE(msg.find("wallPairs"), std::string::npos) << msg;
}


TEST(demSpeciesDict, misspelledKeywordsAreRefusedWithASuggestion)
{
    const wordList valid({"timeStep", "timeStepRatio", "autoSubStep", "species"});
    const std::string msg = demTest::fatalMessage([&]
    {
        checkDemKeywords
        (
            demTest::dictFromString("timeStep 1e-5; timeStepRatoi 10;"), valid, "demCloud c", true
        );
    });
    EXPECT_NE(msg.find("unknown keyword 'timeStepRatoi'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'timeStepRatio'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("autoSubStep"), std::string::npos) << msg;   // the valid list
    // a misspelled sub-dictionary is refused too; an unrelated one (a $macro) only warns
    const std::string sub = demTest::fatalMessage([&]
    {
        checkDemKeywords(demTest::dictFromString("speceis { }"), valid, "demCloud c", true);
    });
    EXPECT_NE(sub.find("did you mean 'species'"), std::string::npos) << sub;
    const std::string macro = demTest::fatalMessage([&]
    {
        checkDemKeywords(demTest::dictFromString("rotation { omega 1; }"), valid, "demCloud c", true);
    });
    EXPECT_TRUE(macro.empty()) << macro;
    // species entries: every keyword must be one the species reads
    const std::string sp = speciesError("dencity 1140;");
    EXPECT_NE(sp.find("'dencity'"), std::string::npos) << sp;
    EXPECT_NE(sp.find("did you mean 'density'"), std::string::npos) << sp;
}
