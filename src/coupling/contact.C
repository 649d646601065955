#include "contact.H"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace rbc
{
namespace coupling
{

void ContactModel::setPair
(
    const std::string& a,
    const std::string& b,
    const SoftRepulsion& s
)
{
    pair_[{std::min(a, b), std::max(a, b)}] = s;
}


const SoftRepulsion* ContactModel::pairFor
(
    const std::string& a,
    const std::string& b
) const
{
    const auto it = pair_.find({std::min(a, b), std::max(a, b)});
    return it == pair_.end() ? nullptr : &it->second;
}


bool ContactModel::wallForce
(
    const Vec3& X,
    const SoftRepulsion& s,
    Vec3& F,
    double& d
) const
{
    // (most points are farther from the walls than the cutoff: no force
    // there, and no crossing; the look-up costs less than the
    // interpolation)
    if (walls_->farther(X, s.cutoff)) return false;
    Vec3 g;
    d = walls_->at(X, g);
    F.setZero();
    if (d < s.cutoff && g.norm() > 0) F = s.force(d)*g.normalized();
    return true;
}


void ContactModel::addWallReactions
(
    const std::deque<membrane::Cell>& cells,
    const std::vector<bool>& active,
    std::vector<Vec3>& R,
    Vec3& unassigned
) const
{
    if (!walls_) return;
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
        if (c >= active.size() || !active[c]) continue;
        const auto it = wall_.find(cells[c].type->name());
        if (it == wall_.end()) continue;
        const SoftRepulsion& s = it->second;
        // (a point with a force is within the cutoff of a wall by the
        // interpolated distance, which is within half a spacing of the
        // true one and puts the wall half a spacing before its nodes, and
        // the box is centred on the node nearest to the point)
        const int reach = 2 + int(std::ceil(s.cutoff + 0.5));
        for (std::size_t j = 0; j < cells[c].size(); ++j)
        {
            Vec3 Fw;
            double d;
            if (!wallForce(cells[c].x[j], s, Fw, d) || Fw.squaredNorm() == 0)
            {
                continue;
            }
            const int id = nearestBoundaryId(walls_->lattice(), cells[c].x[j], reach);
            if (id >= 0 && std::size_t(id) < R.size()) R[std::size_t(id)] -= Fw;
            else unassigned -= Fw;
        }
    }
}


void ContactModel::addForces
(
    const std::deque<membrane::Cell>& cells,
    std::deque<membrane::Points>& F
)
{
    // Walls
    wallCrossings_ = 0;
    crossingCell_ = -1;
    if (walls_)
    {
        for (std::size_t c = 0; c < cells.size(); ++c)
        {
            const auto it = wall_.find(cells[c].type->name());
            if (it == wall_.end()) continue;
            const SoftRepulsion& s = it->second;
            for (std::size_t j = 0; j < cells[c].size(); ++j)
            {
                Vec3 Fw;
                double d;
                if (!wallForce(cells[c].x[j], s, Fw, d)) continue;
                if (d < 0)
                {
                    if (!wallCrossings_) crossingCell_ = cells[c].id;
                    ++wallCrossings_;
                }
                F[c][j] += Fw;
            }
        }
    }

    // Cells: the repulsion of each pair of types looked up once per call
    minSeparation_ = 1e300;
    double h = 0;
    for (const auto& p : pair_) h = std::max(h, p.second.cutoff);
    const std::size_t n = cells.size();
    if (h <= 0 || n < 2) return;

    std::vector<std::string> names;
    std::vector<int> ti(n);
    for (std::size_t c = 0; c < n; ++c)
    {
        const std::string& t = cells[c].type->name();
        const auto it = std::find(names.begin(), names.end(), t);
        ti[c] = int(it - names.begin());
        if (it == names.end()) names.push_back(t);
    }
    const std::size_t nt = names.size();
    std::vector<const SoftRepulsion*> M(nt*nt);
    for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t b = 0; b < nt; ++b)
    {
        M[a*nt + b] = pairFor(names[a], names[b]);
    }

    // Only points within reach of another cell take part: a point of cell
    // c inside the box of a partner cell d, widened by h (the cells' boxes
    // overlap, and the pair of types repels)
    std::vector<Vec3> lo(n), hi(n);
    for (std::size_t c = 0; c < n; ++c)
    {
        lo[c] = hi[c] = cells[c].x.front();
        for (const Vec3& x : cells[c].x)
        {
            lo[c] = lo[c].cwiseMin(x);
            hi[c] = hi[c].cwiseMax(x);
        }
    }
    std::vector<std::vector<std::size_t>> partners(n);
    for (std::size_t c = 0; c < n; ++c)
    for (std::size_t d = c + 1; d < n; ++d)
    {
        if (!M[ti[c]*nt + ti[d]]) continue;
        if (((lo[c].array() - h) > hi[d].array()).any()
         || ((lo[d].array() - h) > hi[c].array()).any())
        {
            continue;
        }
        partners[c].push_back(d);
        partners[d].push_back(c);
    }

    // Those points binned in cubes of the largest cutoff: a dense grid
    // over their box (counting sort) while it is small beside their
    // number, else a hash of the occupied cubes
    std::vector<std::pair<int, int>> active;
    Vec3 alo = Vec3::Constant(1e300), ahi = Vec3::Constant(-1e300);
    for (std::size_t c = 0; c < n; ++c)
    {
        if (partners[c].empty()) continue;
        for (std::size_t j = 0; j < cells[c].size(); ++j)
        {
            const Vec3& x = cells[c].x[j];
            bool near = false;
            for (const std::size_t d : partners[c])
            {
                if (((x.array() + h) >= lo[d].array()).all()
                 && ((x.array() - h) <= hi[d].array()).all())
                {
                    near = true;
                    break;
                }
            }
            if (!near) continue;
            active.push_back({int(c), int(j)});
            alo = alo.cwiseMin(x);
            ahi = ahi.cwiseMax(x);
        }
    }
    if (active.empty()) return;

    // The pairs of point p with the points listed in q: each pair once
    // (the other point of a later cell), the types' repulsion
    auto interact = [&](const std::pair<int, int>& p, const std::pair<int, int>& q)
    {
        const std::size_t c = std::size_t(p.first);
        if (std::size_t(q.first) <= c) return;
        const SoftRepulsion* s = M[ti[c]*nt + ti[q.first]];
        if (!s) return;
        const Vec3 r = cells[c].x[p.second] - cells[q.first].x[q.second];
        const double d = r.norm();
        minSeparation_ = std::min(minSeparation_, d);
        if (d < s->cutoff && d > 0)
        {
            const Vec3 f = s->force(d)*(r/d);
            F[c][p.second] += f;
            F[q.first][q.second] -= f;
        }
    };

    long dims[3];
    double cubes = 1;
    for (int a = 0; a < 3; ++a)
    {
        dims[a] = long(std::floor((ahi[a] - alo[a])/h)) + 1;
        cubes *= double(dims[a]);
    }
    if (cubes <= 8.0*double(active.size()) + 64)
    {
        auto binOf = [&](const Vec3& x, long b[3])
        {
            for (int a = 0; a < 3; ++a)
            {
                b[a] = std::min(dims[a] - 1, std::max(0L, long(std::floor((x[a] - alo[a])/h))));
            }
        };
        const std::size_t nb = std::size_t(dims[0]*dims[1]*dims[2]);
        std::vector<int> start(nb + 1, 0), order(active.size());
        std::vector<std::size_t> binIndex(active.size());
        for (std::size_t p = 0; p < active.size(); ++p)
        {
            long b[3];
            binOf(cells[active[p].first].x[active[p].second], b);
            binIndex[p] = std::size_t((b[2]*dims[1] + b[1])*dims[0] + b[0]);
            ++start[binIndex[p] + 1];
        }
        for (std::size_t b = 0; b < nb; ++b) start[b + 1] += start[b];
        {
            std::vector<int> fill(start.begin(), start.end() - 1);
            for (std::size_t p = 0; p < active.size(); ++p) order[fill[binIndex[p]]++] = int(p);
        }
        for (std::size_t p = 0; p < active.size(); ++p)
        {
            long b[3];
            binOf(cells[active[p].first].x[active[p].second], b);
            for (long e = std::max(0L, b[2] - 1); e <= std::min(dims[2] - 1, b[2] + 1); ++e)
            for (long bj = std::max(0L, b[1] - 1); bj <= std::min(dims[1] - 1, b[1] + 1); ++bj)
            for (long bi = std::max(0L, b[0] - 1); bi <= std::min(dims[0] - 1, b[0] + 1); ++bi)
            {
                const std::size_t k = std::size_t((e*dims[1] + bj)*dims[0] + bi);
                for (int o = start[k]; o < start[k + 1]; ++o)
                {
                    interact(active[p], active[order[o]]);
                }
            }
        }
        return;
    }

    struct Key
    {
        long i, j, k;
        bool operator==(const Key& o) const { return i == o.i && j == o.j && k == o.k; }
    };
    struct Hash
    {
        std::size_t operator()(const Key& q) const
        {
            return std::size_t(q.i*73856093L ^ q.j*19349663L ^ q.k*83492791L);
        }
    };
    std::unordered_map<Key, std::vector<std::pair<int, int>>, Hash> bins;
    auto keyOf = [h](const Vec3& x)
    {
        return Key{long(std::floor(x[0]/h)), long(std::floor(x[1]/h)), long(std::floor(x[2]/h))};
    };
    for (const auto& p : active) bins[keyOf(cells[p.first].x[p.second])].push_back(p);
    for (const auto& p : active)
    {
        const Key k0 = keyOf(cells[p.first].x[p.second]);
        for (long a = -1; a <= 1; ++a)
        for (long b = -1; b <= 1; ++b)
        for (long e = -1; e <= 1; ++e)
        {
            const auto it = bins.find(Key{k0.i + a, k0.j + b, k0.k + e});
            if (it == bins.end()) continue;
            for (const auto& q : it->second) interact(p, q);
        }
    }
}

} // End namespace coupling
} // End namespace rbc
