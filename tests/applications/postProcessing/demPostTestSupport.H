// Shared helpers of the post-processing tests: reading the utilities' tables
// and legacy VTK files back, and synthetic clouds written into a case.
#ifndef demPostTestSupport_H
#define demPostTestSupport_H

#include "demTestCase.H"
#include "demCloudIO.H"

#include <gtest/gtest.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace Foam
{
namespace demTest
{

//- A whitespace table with a '# time ...' header: column name -> values
struct table
{
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;

    int column(const std::string& name) const
    {
        for (size_t i = 0; i < names.size(); ++i)
        {
            if (names[i] == name) return int(i);
        }
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
    double at(size_t row, const std::string& name) const
    {
        return rows.at(row).at(size_t(column(name)));
    }
};


inline table readTable(const std::string& path)
{
    table t;
    std::ifstream is(path);
    EXPECT_TRUE(is.good()) << "cannot read " << path;
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty()) continue;
        if (line[0] == '#')
        {
            std::istringstream ls(line.substr(1, line.find('(') - 1));
            std::vector<std::string> w;
            std::string s;
            while (ls >> s) w.push_back(s);
            if (!w.empty() && w[0] == "time") t.names = w;
            continue;
        }
        std::istringstream ls(line);
        std::vector<double> r;
        std::string s;
        while (ls >> s) r.push_back(s == "nan" || s == "-nan" ? NAN : std::stod(s));
        t.rows.push_back(r);
    }
    return t;
}


//- The whole file as a string
inline std::string readFile(const std::string& path)
{
    std::ifstream is(path);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}


//- Numbers following the line that starts with 'key' in a legacy VTK file
inline std::vector<double> vtkSection
(
    const std::string& text,
    const std::string& key,
    size_t count
)
{
    std::vector<double> v;
    const auto pos = text.find("\n" + key);
    if (pos == std::string::npos) return v;
    std::istringstream is(text.substr(text.find('\n', pos + 1) + 1));
    double x;
    while (v.size() < count && is >> x) v.push_back(x);
    return v;
}


//- The integer after 'key' in a legacy VTK file ("POINTS 12 double": 12)
inline long vtkCount(const std::string& text, const std::string& key)
{
    const auto pos = text.find("\n" + key + " ");
    if (pos == std::string::npos) return -1;
    return std::stol(text.substr(pos + key.size() + 2));
}

} // End namespace demTest
} // End namespace Foam

#endif
