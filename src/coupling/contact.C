#include "contact.H"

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
                Vec3 g;
                const double d = walls_->at(cells[c].x[j], g);
                if (d < 0)
                {
                    if (!wallCrossings_) crossingCell_ = cells[c].id;
                    ++wallCrossings_;
                }
                if (d < s.cutoff && g.norm() > 0)
                {
                    F[c][j] += s.force(d)*g.normalized();
                }
            }
        }
    }

    // Cells: points binned in cubes of the largest cutoff
    minSeparation_ = 1e300;
    double h = 0;
    for (const auto& p : pair_) h = std::max(h, p.second.cutoff);
    if (h <= 0 || cells.size() < 2) return;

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
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
        for (std::size_t j = 0; j < cells[c].size(); ++j)
        {
            bins[keyOf(cells[c].x[j])].push_back({int(c), int(j)});
        }
    }
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
        for (std::size_t j = 0; j < cells[c].size(); ++j)
        {
            const Vec3& xj = cells[c].x[j];
            const Key k0 = keyOf(xj);
            for (long a = -1; a <= 1; ++a)
            for (long b = -1; b <= 1; ++b)
            for (long e = -1; e <= 1; ++e)
            {
                const auto it = bins.find(Key{k0.i + a, k0.j + b, k0.k + e});
                if (it == bins.end()) continue;
                for (const auto& q : it->second)
                {
                    // each pair once: the other point of a later cell
                    if (std::size_t(q.first) <= c) continue;
                    const SoftRepulsion* s = pairFor
                    (
                        cells[c].type->name(), cells[q.first].type->name()
                    );
                    if (!s) continue;
                    const Vec3 r = xj - cells[q.first].x[q.second];
                    const double d = r.norm();
                    minSeparation_ = std::min(minSeparation_, d);
                    if (d < s->cutoff && d > 0)
                    {
                        const Vec3 f = s->force(d)*(r/d);
                        F[c][j] += f;
                        F[q.first][q.second] -= f;
                    }
                }
            }
        }
    }
}

} // End namespace coupling
} // End namespace rbc
