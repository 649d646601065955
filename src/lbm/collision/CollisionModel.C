#include "CollisionModel.H"

#include <sstream>
#include <stdexcept>

namespace rbc
{
namespace lbm
{

CollisionModel::CollisionModel(const Options& opts)
:
    tau_(option(opts, "tau"))
{
    if (!(tau_ > 0.5))
    {
        std::ostringstream os;
        os  << "relaxation time tau = " << tau_
            << " must be > 0.5 (tau = 3 nu_lb + 1/2)";
        throw std::invalid_argument(os.str());
    }
}


std::map<std::string, CollisionModel::Factory>& CollisionModel::table()
{
    static std::map<std::string, Factory> t;
    return t;
}


bool CollisionModel::add(const std::string& name, Factory f)
{
    table()[name] = std::move(f);
    return true;
}


std::vector<std::string> CollisionModel::names()
{
    std::vector<std::string> n;
    for (const auto& kv : table()) n.push_back(kv.first);
    return n;
}


std::unique_ptr<CollisionModel> CollisionModel::New
(
    const std::string& name,
    const Options& opts
)
{
    auto it = table().find(name);
    if (it == table().end())
    {
        std::ostringstream os;
        os  << "unknown collision model '" << name << "', valid models:";
        for (const auto& n : names()) os << ' ' << n;
        throw std::invalid_argument(os.str());
    }
    return it->second(opts);
}


double CollisionModel::option
(
    const Options& opts,
    const std::string& key,
    double def
)
{
    auto it = opts.find(key);
    return it == opts.end() ? def : it->second;
}


double CollisionModel::option(const Options& opts, const std::string& key)
{
    auto it = opts.find(key);
    if (it == opts.end())
    {
        throw std::invalid_argument("missing collision option '" + key + "'");
    }
    return it->second;
}

} // End namespace lbm
} // End namespace rbc
