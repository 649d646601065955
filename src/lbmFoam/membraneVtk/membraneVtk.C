#include "membraneVtk.H"
#include "Cell.H"
#include "OSspecific.H"
#include "IFstream.H"
#include "OFstream.H"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

rbc::membrane::TriMesh Foam::readVtpSurface(const fileName& file, const scalar scale)
{
    namespace mb = rbc::membrane;
    if (!isFile(file))
    {
        throw mb::MeshError(file + ": no such file");
    }
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* pd = reader->GetOutput();
    if (!pd || pd->GetNumberOfPoints() == 0)
    {
        throw mb::MeshError(file + ": no points read");
    }
    mb::Points x(pd->GetNumberOfPoints());
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
        double p[3];
        pd->GetPoint(i, p);
        x[i] = scale*mb::Vec3(p[0], p[1], p[2]);
    }
    std::vector<mb::Triangle> tri;
    vtkCellArray* polys = pd->GetPolys();
    auto ids = vtkSmartPointer<vtkIdList>::New();
    polys->InitTraversal();
    while (polys->GetNextCell(ids))
    {
        // fan triangulation of polygons
        for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
        {
            tri.push_back
            ({
                int(ids->GetId(0)), int(ids->GetId(k)), int(ids->GetId(k + 1))
            });
        }
    }
    try
    {
        return mb::TriMesh(std::move(x), std::move(tri));
    }
    catch (const mb::MeshError& e)
    {
        throw mb::MeshError(file + ": " + e.what());
    }
}


Foam::membraneVtkWriter::membraneVtkWriter
(
    const fileName& casePath,
    const scalar startTime
)
:
    pvd_(casePath/"membranes.pvd"),
    dir_(casePath/"membranes")
{
    mkDir(dir_);
    // Keep the entries of an earlier run whose files are there: those
    // after the start time too (a restart from an earlier time had dropped
    // them while their files and time directories stayed, and ParaView
    // showed the flow of later times beside a frozen membrane)
    // (a negative start time: a new series, as rbcStretch's equilibria)
    std::ifstream in(startTime < 0 ? "" : pvd_.c_str());
    const std::regex re("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    std::string line;
    while (std::getline(in, line))
    {
        std::smatch m;
        if (std::regex_search(line, m, re))
        {
            const fileName f(m[2].str());
            if (isFile(pvd_.path()/f)) add({std::stod(m[1]), f, false});
        }
    }
    startTime_ = startTime;
}


void Foam::membraneVtkWriter::add(const Entry& e)
{
    for (Entry& x : entries_)
    {
        if (x.file == e.file)
        {
            x = e;
            return;
        }
    }
    auto at = std::find_if
    (
        entries_.begin(), entries_.end(),
        [&e](const Entry& x) { return x.time > e.time; }
    );
    entries_.insert(at, e);
}


namespace
{

// The shortest decimal that reads back as t: the series' times equal the
// time directories' values (6 digits had put 0.00037037034 at 0.00037037,
// below its directory's time, and ParaView had shown the next write's
// membrane beside its flow)
std::string shortest(const double t)
{
    for (int p = 6; p < 17; ++p)
    {
        std::ostringstream os;
        os.precision(p);
        os << t;
        if (std::stod(os.str()) == t) return os.str();
    }
    std::ostringstream os;
    os.precision(17);
    os << t;
    return os.str();
}

} // End anonymous namespace


void Foam::membraneVtkWriter::writeSeries() const
{
    std::ofstream os(pvd_.c_str());
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& e : entries_)
    {
        os  << "  <DataSet timestep=\"" << shortest(e.time)
            << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
    }
    os  << "</Collection>\n</VTKFile>\n";
}


Foam::fileName Foam::membraneVtkWriter::write
(
    const label keep,
    const bool keepExisting,
    const word& timeName,
    const std::deque<rbc::membrane::Cell>& cells,
    const std::vector<std::string>& typeNames,
    const point& origin,
    const scalar dx,
    const scalar velocityToSI,
    const scalar forceToSI
)
{
    std::ostringstream name;
    name << "membranes_" << timeName.c_str() << ".vtp";
    const fileName file = dir_/name.str();
    const fileName entry = fileName("membranes")/name.str();
    const scalar time = std::stod(timeName);
    if (keepExisting && isFile(file))
    {
        add({time, entry, false});
        writeSeries();
        return file;
    }

    auto points = vtkSmartPointer<vtkPoints>::New();
    // (in double, as velocity and force: float had rounded them to 6e-8)
    points->SetDataTypeToDouble();
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    auto vel = vtkSmartPointer<vtkDoubleArray>::New();
    vel->SetName("velocity");
    vel->SetNumberOfComponents(3);
    auto force = vtkSmartPointer<vtkDoubleArray>::New();
    force->SetName("force");
    force->SetNumberOfComponents(3);
    auto pointCell = vtkSmartPointer<vtkIntArray>::New();
    pointCell->SetName("cellId");
    auto triCell = vtkSmartPointer<vtkIntArray>::New();
    triCell->SetName("cellId");
    auto triType = vtkSmartPointer<vtkIntArray>::New();
    triType->SetName("typeId");

    vtkIdType base = 0;
    for (const rbc::membrane::Cell& c : cells)
    {
        const auto it =
            std::find(typeNames.begin(), typeNames.end(), c.type->name());
        const int typeId = int(it - typeNames.begin());
        for (std::size_t j = 0; j < c.size(); ++j)
        {
            points->InsertNextPoint
            (
                origin.x() + dx*c.x[j][0],
                origin.y() + dx*c.x[j][1],
                origin.z() + dx*c.x[j][2]
            );
            const auto v = velocityToSI*c.v[j];
            const auto f = forceToSI*c.F[j];
            vel->InsertNextTuple3(v[0], v[1], v[2]);
            force->InsertNextTuple3(f[0], f[1], f[2]);
            pointCell->InsertNextValue(c.id);
        }
        for (const auto& T : c.type->mesh().triangles())
        {
            const vtkIdType ids[3] = {base + T[0], base + T[1], base + T[2]};
            polys->InsertNextCell(3, ids);
            triCell->InsertNextValue(c.id);
            triType->InsertNextValue(typeId);
        }
        base += vtkIdType(c.size());
    }

    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetPolys(polys);
    pd->GetPointData()->AddArray(vel);
    pd->GetPointData()->AddArray(force);
    pd->GetPointData()->AddArray(pointCell);
    pd->GetCellData()->AddArray(triCell);
    pd->GetCellData()->AddArray(triType);

    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetFileName(file.c_str());
    writer->SetInputData(pd);
    writer->SetDataModeToBinary();
    writer->Write();

    // the same time written again (a run that ends on a write time, or
    // an earlier run's time): one entry, or a purge would count it twice
    add({time, entry, true});
    if (keep > 0)
    {
        // this run's files after its start, as OpenFOAM purges only the
        // times it wrote
        const scalar after = startTime_ + 1e-12*std::abs(startTime_);
        std::vector<std::size_t> purgeable;
        for (std::size_t i = 0; i < entries_.size(); ++i)
        {
            if (entries_[i].thisRun && entries_[i].time > after)
            {
                purgeable.push_back(i);
            }
        }
        if (purgeable.size() > std::size_t(keep))
        {
            const std::size_t n = purgeable.size() - keep;
            for (std::size_t j = n; j-- > 0; )
            {
                const std::size_t i = purgeable[j];
                Foam::rm(pvd_.path()/entries_[i].file);
                entries_.erase(entries_.begin() + i);
            }
        }
    }
    writeSeries();
    return file;
}
