// demProgressTable: the log's progress table (issue 16): cell formats (significant
// digits, counts, h:mm:ss), alignment of header and rows, the header before the first row
// and every 'headerEvery' rows, and the refusals (a row of the wrong size, a column added
// after the first row).
#include "demProgressTable.H"
#include "OStringStream.H"

#include <gtest/gtest.h>
#include <limits>
#include <sstream>

using namespace Foam;

TEST(demProgressTable, cellFormats)
{
    EXPECT_EQ(demProgressTable::sig(20.802719058387112), "20.803");
    EXPECT_EQ(demProgressTable::sig(1.6552664171630684e-11), "1.6553e-11");
    EXPECT_EQ(demProgressTable::sig(0.05, 6), "0.05");
    EXPECT_EQ(demProgressTable::sig(123456789.0, 6), "1.23457e+08");
    EXPECT_EQ(demProgressTable::sig(97.8123, 4), "97.81");
    EXPECT_EQ(demProgressTable::sig(std::numeric_limits<double>::quiet_NaN()), "-");
    EXPECT_EQ(demProgressTable::count(1234567890123LL), "1234567890123");
    EXPECT_EQ(demProgressTable::hms(0), "0:00:00");
    EXPECT_EQ(demProgressTable::hms(59.4), "0:00:59");
    EXPECT_EQ(demProgressTable::hms(59.6), "0:01:00");
    EXPECT_EQ(demProgressTable::hms(3*3600 + 25*60 + 7), "3:25:07");
    EXPECT_EQ(demProgressTable::hms(250*3600.0), "250:00:00");
    EXPECT_EQ(demProgressTable::hms(-1), "-");
    EXPECT_EQ(demProgressTable::hms(std::numeric_limits<double>::infinity()), "-");
}


TEST(demProgressTable, alignedRowsAndRepeatedHeader)
{
    demProgressTable t("cloud |", 3);
    t.addColumn("Time", 8);
    t.addColumn("kinetic [J]", 4);      // widened to its header
    t.addColumn("ETA", 9);
    EXPECT_EQ(t.header(), "cloud |      Time  kinetic [J]        ETA");
    EXPECT_EQ(t.row({"0.1", "2.5e-05", "0:00:03"}), "cloud |       0.1      2.5e-05    0:00:03");
    EXPECT_EQ(t.row({"0.1", "2.5e-05", "0:00:03"}).size(), t.header().size());

    OStringStream os;
    for (int i = 0; i < 7; ++i)
    {
        t.print(os, {std::to_string(i), "1", "0:00:00"});
    }
    std::istringstream is(os.str());
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(is, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 7u + 3u);    // headers before rows 1, 4 and 7
    for (size_t i : {0u, 4u, 8u}) EXPECT_EQ(lines[i], t.header()) << i;
    EXPECT_EQ(lines[9], "cloud |         6            1    0:00:00");
    EXPECT_EQ(t.nRows(), 7);
}


TEST(demProgressTable, badUseIsRefused)
{
    demProgressTable t("x |");
    t.addColumn("a", 3);
    EXPECT_THROW(t.row({"1", "2"}), Foam::error);
    OStringStream os;
    t.print(os, {"1"});
    EXPECT_THROW(t.addColumn("b", 3), Foam::error);
}
