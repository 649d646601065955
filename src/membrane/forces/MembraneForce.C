#include "MembraneForce.H"

#include <sstream>
#include <stdexcept>

namespace rbc
{
namespace membrane
{

std::map<std::string, MembraneForce::Entry>& MembraneForce::table()
{
    static std::map<std::string, Entry> t;
    return t;
}


double MembraneForce::modulus(const Moduli& m, const std::string& name)
{
    const auto it = m.find(name);
    if (it == m.end())
    {
        throw std::invalid_argument("missing modulus " + name);
    }
    return it->second;
}


void MembraneForce::addBatch(const ShapeBatch&, ForceSumBatch&) const
{
    throw std::logic_error("membrane force " + type() + " has no batched form");
}


bool MembraneForce::add
(
    const std::string& name,
    Factory f,
    std::vector<ModulusInfo> moduli
)
{
    table()[name] = Entry{std::move(f), std::move(moduli)};
    return true;
}


void MembraneForce::addForces(const Points& x, Points& F) const
{
    Shape s;
    ForceSum sum;
    s.measure(mesh_, x);
    sum.reset(F);
    add(s, sum);
    sum.apply(mesh_, s);
}


std::vector<std::string> MembraneForce::names()
{
    std::vector<std::string> n;
    for (const auto& e : table()) n.push_back(e.first);
    return n;
}


bool MembraneForce::found(const std::string& name)
{
    return table().count(name) != 0;
}


const std::vector<ModulusInfo>& MembraneForce::moduli(const std::string& name)
{
    const auto it = table().find(name);
    if (it == table().end())
    {
        std::ostringstream os;
        os  << "unknown membrane force term " << name << "; valid terms:";
        for (const auto& n : names()) os << ' ' << n;
        throw std::invalid_argument(os.str());
    }
    return it->second.moduli;
}


std::unique_ptr<MembraneForce> MembraneForce::New
(
    const std::string& name,
    const TriMesh& rest,
    const Moduli& moduli
)
{
    MembraneForce::moduli(name);    // throws with the list if unknown
    return table().at(name).factory(rest, moduli);
}

} // End namespace membrane
} // End namespace rbc
