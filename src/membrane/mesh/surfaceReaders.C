#include "surfaceReaders.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace rbc
{
namespace membrane
{

namespace
{

// Raw polygon soup as read
struct Soup
{
    Points points;
    std::vector<std::vector<int>> polygons;
};

[[noreturn]] void fail(const std::string& file, const std::string& what)
{
    throw MeshError(file + ": " + what);
}

std::string readAll(const std::string& file)
{
    std::ifstream is(file, std::ios::binary);
    if (!is) fail(file, "cannot open the file");
    std::ostringstream os;
    os << is.rdbuf();
    if (is.bad()) fail(file, "read error");
    return os.str();
}

std::string lower(std::string s)
{
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

double toDouble(const std::string& file, const std::string& tok)
{
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0' || !std::isfinite(v))
    {
        fail(file, "bad number '" + tok + "'");
    }
    return v;
}

long toLong(const std::string& file, const std::string& tok)
{
    char* end = nullptr;
    const long v = std::strtol(tok.c_str(), &end, 10);
    if (tok.empty() || *end != '\0') fail(file, "bad integer '" + tok + "'");
    return v;
}

// Three coordinates from a stream
Vec3 readVec(const std::string& file, std::istream& is, const std::string& where)
{
    std::string x, y, z;
    if (!(is >> x >> y >> z)) fail(file, where + ": incomplete point");
    return Vec3(toDouble(file, x), toDouble(file, y), toDouble(file, z));
}

// STL, binary or ASCII
Soup readSTL(const std::string& file, const std::string& data)
{
    Soup s;
    if (data.size() >= 84)
    {
        std::uint32_t n;
        std::memcpy(&n, data.data() + 80, 4);
        if (data.size() == 84 + 50*std::uint64_t(n))
        {
            for (std::uint32_t f = 0; f < n; ++f)
            {
                const char* rec = data.data() + 84 + 50*std::size_t(f);
                std::vector<int> poly;
                for (int v = 0; v < 3; ++v)
                {
                    float c[3];
                    std::memcpy(c, rec + 12*(v + 1), 12);
                    poly.push_back(int(s.points.size()));
                    s.points.emplace_back(c[0], c[1], c[2]);
                }
                s.polygons.push_back(poly);
            }
            return s;
        }
    }

    std::istringstream is(data);
    std::string tok;
    if (!(is >> tok) || lower(tok) != "solid")
    {
        fail(file, "neither binary STL (size is not 84 + 50 n) nor ASCII"
            " STL (does not start with 'solid')");
    }
    std::vector<int> loop;
    bool inLoop = false;
    while (is >> tok)
    {
        const std::string t = lower(tok);
        if (t == "outer") { loop.clear(); inLoop = true; }
        else if (t == "vertex")
        {
            if (!inLoop) fail(file, "vertex outside an outer loop");
            loop.push_back(int(s.points.size()));
            s.points.push_back(readVec(file, is, "vertex"));
        }
        else if (t == "endloop")
        {
            s.polygons.push_back(loop);
            inLoop = false;
        }
    }
    return s;
}

// OBJ: v and f lines
Soup readOBJ(const std::string& file, const std::string& data)
{
    Soup s;
    std::istringstream is(data);
    std::string line;
    int lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        std::istringstream ls(line);
        std::string key;
        if (!(ls >> key)) continue;
        if (key == "v")
        {
            s.points.push_back
            (
                readVec(file, ls, "line " + std::to_string(lineNo))
            );
        }
        else if (key == "f")
        {
            std::vector<int> poly;
            std::string tok;
            while (ls >> tok)
            {
                const long i = toLong(file, tok.substr(0, tok.find('/')));
                const long nv = long(s.points.size());
                const long idx = i > 0 ? i - 1 : nv + i;
                if (i == 0 || idx < 0 || idx >= nv)
                {
                    fail(file, "line " + std::to_string(lineNo)
                        + ": vertex index " + tok + " out of range");
                }
                poly.push_back(int(idx));
            }
            s.polygons.push_back(poly);
        }
    }
    return s;
}

// Legacy ASCII VTK POLYDATA, file versions up to 4.2 (cells as counted
// lists) and 5.1 (OFFSETS and CONNECTIVITY arrays)
Soup readVTK(const std::string& file, const std::string& data)
{
    std::istringstream is(data);
    std::string line;
    std::getline(is, line);     // # vtk DataFile Version x.y
    if (lower(line).find("vtk") == std::string::npos)
    {
        fail(file, "not a legacy VTK file (first line '" + line + "')");
    }
    std::getline(is, line);     // title
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    std::size_t i = 0;
    const auto next = [&]() -> const std::string&
    {
        if (i >= tok.size()) fail(file, "unexpected end of file");
        return tok[i++];
    };
    const auto word = [&]() { return lower(next()); };
    const auto integer = [&]() { return toLong(file, next()); };
    const auto count = [&]()    // a list length that the file can hold
    {
        const long n = integer();
        if (n < 0 || n > long(tok.size())) fail(file, "bad count");
        return n;
    };
    if (word() != "ascii") fail(file, "only ASCII legacy VTK is read");
    if (word() != "dataset" || word() != "polydata")
    {
        fail(file, "not DATASET POLYDATA");
    }
    const auto isSection = [&](const std::string& t)
    {
        for (const char* k : {"points", "polygons", "triangle_strips",
            "vertices", "lines", "point_data", "cell_data", "field"})
        {
            if (t == k) return true;
        }
        return false;
    };

    Soup s;
    while (i < tok.size())
    {
        const std::string t = word();
        if (t == "points")
        {
            const long n = count();
            next();     // data type
            for (long p = 0; p < n; ++p)
            {
                const double x = toDouble(file, next());
                const double y = toDouble(file, next());
                s.points.emplace_back(x, y, toDouble(file, next()));
            }
        }
        else if (t == "metadata")
        {
            while (i < tok.size() && !isSection(lower(tok[i]))) ++i;
        }
        else if (t == "polygons" || t == "triangle_strips"
              || t == "vertices" || t == "lines")
        {
            const long n = count();
            const long size = count();
            std::vector<std::vector<int>> cells;
            if (i < tok.size() && lower(tok[i]) == "offsets")   // 5.1
            {
                ++i;
                next();
                std::vector<long> off(n);
                for (long& o : off) o = integer();
                if (word() != "connectivity") fail(file, "no CONNECTIVITY");
                next();
                std::vector<int> conn(size);
                for (int& c : conn) c = int(integer());
                for (long c = 0; c + 1 < n; ++c)
                {
                    if (off[c] < 0 || off[c] > off[c + 1] || off[c + 1] > size)
                    {
                        fail(file, "bad OFFSETS");
                    }
                    cells.emplace_back(conn.begin() + off[c],
                        conn.begin() + off[c + 1]);
                }
            }
            else
            {
                for (long c = 0; c < n; ++c)
                {
                    std::vector<int> ids(count());
                    for (int& v : ids) v = int(integer());
                    cells.push_back(ids);
                }
            }
            for (const auto& ids : cells)
            {
                if (t == "polygons") s.polygons.push_back(ids);
                if (t != "triangle_strips") continue;
                for (std::size_t j = 0; j + 2 < ids.size(); ++j)
                {
                    const int a = ids[j], b = ids[j + 1], c = ids[j + 2];
                    if (j % 2) s.polygons.push_back({b, a, c});
                    else s.polygons.push_back({a, b, c});
                }
            }
        }
        else if (t == "point_data" || t == "cell_data" || t == "field")
        {
            break;  // attributes: not needed
        }
        else fail(file, "unexpected keyword '" + t + "'");
    }
    return s;
}

// Merge coincident points, drop unused ones, fan-triangulate
TriMesh toMesh(const std::string& file, Soup s, double scale)
{
    if (s.points.empty() || s.polygons.empty())
    {
        fail(file, "no points or no polygons");
    }
    Vec3 lo = s.points[0], hi = s.points[0];
    for (const Vec3& p : s.points)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double tol = 1e-9*(hi - lo).norm();
    const double cell = tol > 0 ? tol : 1;

    // Grid hash with cell = tol: a partner within tol is in a neighbour cell
    const auto key = [](long long i, long long j, long long k)
    {
        return (i*73856093LL) ^ (j*19349663LL) ^ (k*83492791LL);
    };
    std::unordered_multimap<long long, int> grid;
    std::vector<int> id(s.points.size());
    Points merged;
    for (std::size_t p = 0; p < s.points.size(); ++p)
    {
        const Vec3 c = ((s.points[p] - lo)/cell).array().floor();
        const long long ci = static_cast<long long>(c[0]), cj = static_cast<long long>(c[1]),
            ck = static_cast<long long>(c[2]);
        int found = -1;
        for (int di = -1; di <= 1 && found < 0; ++di)
        for (int dj = -1; dj <= 1 && found < 0; ++dj)
        for (int dk = -1; dk <= 1 && found < 0; ++dk)
        {
            const auto range = grid.equal_range(key(ci + di, cj + dj, ck + dk));
            for (auto it = range.first; it != range.second; ++it)
            {
                if ((merged[it->second] - s.points[p]).norm() <= tol)
                {
                    found = it->second;
                    break;
                }
            }
        }
        if (found < 0)
        {
            found = int(merged.size());
            merged.push_back(s.points[p]);
            grid.emplace(key(ci, cj, ck), found);
        }
        id[p] = found;
    }

    std::vector<Triangle> tris;
    for (const auto& poly : s.polygons)
    {
        if (poly.size() < 3) fail(file, "a polygon with fewer than 3 points");
        for (int v : poly)
        {
            if (v < 0 || v >= int(id.size()))
            {
                fail(file, "point index " + std::to_string(v) + " out of range");
            }
        }
        for (std::size_t j = 1; j + 1 < poly.size(); ++j)
        {
            tris.push_back({id[poly[0]], id[poly[j]], id[poly[j + 1]]});
        }
    }

    std::vector<int> renum(merged.size(), -1);
    Points x;
    for (Triangle& T : tris)
    {
        for (int& v : T)
        {
            if (renum[v] < 0)
            {
                renum[v] = int(x.size());
                x.push_back(scale*merged[v]);
            }
            v = renum[v];
        }
    }
    try
    {
        return TriMesh(std::move(x), std::move(tris));
    }
    catch (const MeshError& e)
    {
        fail(file, e.what());
    }
}

std::ofstream openOut(const std::string& file)
{
    std::ofstream os(file);
    if (!os) fail(file, "cannot open for writing");
    os << std::setprecision(std::numeric_limits<double>::max_digits10);
    return os;
}

} // End anonymous namespace


TriMesh readSurface(const std::string& fileName, double scale)
{
    const auto slash = fileName.find_last_of("/\\");
    const std::string base =
        slash == std::string::npos ? fileName : fileName.substr(slash + 1);
    const auto dot = base.rfind('.');
    const std::string ext =
        dot == std::string::npos ? "" : lower(base.substr(dot + 1));
    if (ext != "stl" && ext != "obj" && ext != "vtk")
    {
        fail(fileName, "unknown surface format '"
            + (ext.empty() ? "no extension" : "." + ext)
            + "' (.stl, .obj or .vtk)");
    }
    if (!(scale > 0) || !std::isfinite(scale))
    {
        fail(fileName, "scale must be positive");
    }
    const std::string data = readAll(fileName);
    Soup s =
        ext == "stl" ? readSTL(fileName, data)
      : ext == "obj" ? readOBJ(fileName, data)
      : readVTK(fileName, data);
    return toMesh(fileName, std::move(s), scale);
}


void writeSTL(const std::string& fileName, const TriMesh& m, const Points& x)
{
    if (x.size() != m.nPoints()) fail(fileName, "point count mismatch");
    std::ofstream os = openOut(fileName);
    os  << "solid rbcLbmFoam\n";
    for (const Triangle& T : m.triangles())
    {
        const Vec3 n =
            (x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).normalized();
        os  << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z()
            << "\n  outer loop\n";
        for (int v : T)
        {
            os  << "   vertex " << x[v].x() << ' ' << x[v].y() << ' '
                << x[v].z() << '\n';
        }
        os  << "  endloop\n endfacet\n";
    }
    os  << "endsolid rbcLbmFoam\n";
    if (!os) fail(fileName, "write error");
}


void writeOBJ(const std::string& fileName, const TriMesh& m, const Points& x)
{
    if (x.size() != m.nPoints()) fail(fileName, "point count mismatch");
    std::ofstream os = openOut(fileName);
    os  << "# rbcLbmFoam membrane: " << x.size() << " points, "
        << m.triangles().size() << " triangles\n";
    for (const Vec3& p : x)
    {
        os  << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    for (const Triangle& T : m.triangles())
    {
        os  << "f " << T[0] + 1 << ' ' << T[1] + 1 << ' ' << T[2] + 1 << '\n';
    }
    if (!os) fail(fileName, "write error");
}

} // End namespace membrane
} // End namespace rbc
