// bench_fe_rod — FTB vs CalculiX on a free-free TET10 connecting rod (issue 3, item 7).
//
//   bench_fe_rod [--workdir DIR] [--h MM] [--modes N] [--ccx-mass] [--no-ccx] [--reduce-only]
//
// 1. gmsh meshes tests/benchmarks/rod.geo (a 250 cc motocross rod: 105 mm centres, Ø34 big end,
//    Ø17 small end, I-section shank; steel) into TET10, written as Nastran bulk data and read
//    by FTB through a deck that INCLUDEs it (mm-t-s units, E = 206 GPa, ν = 0.3, ρ = 7850 kg/m³).
// 2. FTB: read, assembly and the lowest N + 6 eigenpairs (N elastic modes after the 6 rigid-body
//    ones, default N = 20) — GeneralizedEigenSolver (CHOLMOD + Spectra shift-invert Lanczos).
// 3. ccx *FREQUENCY with the same N + 6 modes on the same mesh (C3D10), both cores
//    (OMP_NUM_THREADS and CCX_NPROC_* = 2, as OpenBLAS uses them for FTB).
// 4. FTB: Craig–Bampton reduction with two RBE3 bore spiders (big end, small end) and 20
//    fixed-interface modes, with everything ReducedPart holds (inertia integrals, K_G, load
//    cases, stress recovery), through the cache: the first call reduces and writes the .ftbsm,
//    the second reads it back. The reduced free-free frequencies are compared with step 2's.
// Each phase runs in a child process so that its wall time and peak memory are its own: FTB's
// from getrusage of the child (wait4), ccx's from /usr/bin/time -v when it is installed (Debian
// package `time`; else wait4 too). Prints a report and writes DIR/bench_fe_rod.json; exit 0
// when FTB is at least 2× faster than ccx with elastic frequencies within 0.1 %, 1 otherwise.
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "calculix_runner.h"  // FE-B's deck writer and .dat parser (tests/core/fe)
#include "fe/bdf_reader.h"
#include "fe/craig_bampton.h"
#include "fe/fe_assembly.h"
#include "fe/reduction_cache.h"
#include "fe/supernode.h"
#include "linalg/generalized_eigen_solver.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The bars.
constexpr double kRequiredSpeedup = 2.0;
constexpr double kFrequencyTolerance = 1e-3;

struct Phase {
  int status = -1;
  double wall_s = 0.0;
  double peak_mb = 0.0;
};

// Run `body` in a child process; its wall time and peak resident memory.
template <typename F>
Phase inChild(F body) {
  Phase p;
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    int rc = 1;
    try {
      rc = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_fe_rod: %s\n", e.what());
    }
    std::fflush(stdout);
    _exit(rc);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  p.wall_s = since(t0);
  p.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  p.peak_mb = ru.ru_maxrss / 1024.0;  // kilobytes on Linux
  return p;
}

// Run a program (argv[0] looked up in PATH) with stdout/stderr to `log`.
Phase runProgram(const std::vector<std::string>& argv, const std::string& cwd,
                 const std::string& log) {
  return inChild([&]() {
    if (chdir(cwd.c_str()) != 0) return 127;
    FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    return 127;
  });
}

// Results a child hands back: "key value..." lines.
std::map<std::string, std::vector<double>> readResults(const std::string& path) {
  std::map<std::string, std::vector<double>> r;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    double v;
    while (s >> v)
      r[key].push_back(v);
  }
  return r;
}

void writeResult(std::ofstream& out, const std::string& key, const std::vector<double>& v) {
  out << key;
  char buf[40];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, " %.17g", x);
    out << buf;
  }
  out << "\n";
}

double scalar(const std::map<std::string, std::vector<double>>& r, const std::string& k) {
  const auto it = r.find(k);
  return it == r.end() || it->second.empty() ? NAN : it->second[0];
}

}  // namespace

int main(int argc, char** argv) {
  std::string workdir = "bench_fe_rod";
  std::string geo = std::string(FTB_BENCH_SOURCE_DIR) + "/rod.geo";
  double h = 2.35;
  int elastic_modes = 20;
  bool ccx_mass = false, run_ccx = true, run_modes = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_fe_rod: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--workdir")
      workdir = next();
    else if (a == "--h")
      h = std::atof(next().c_str());
    else if (a == "--modes")
      elastic_modes = std::atoi(next().c_str());
    else if (a == "--geo")
      geo = next();
    else if (a == "--ccx-mass")
      ccx_mass = true;
    else if (a == "--no-ccx")
      run_ccx = false;
    else if (a == "--reduce-only")
      run_modes = run_ccx = false;
    else {
      std::fprintf(stderr,
                   "usage: bench_fe_rod [--workdir DIR] [--h MM] [--modes N] [--ccx-mass] "
                   "[--no-ccx] [--reduce-only]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(workdir);
  workdir = std::filesystem::absolute(workdir).string();
  const int nev = elastic_modes + 6;

  // --- 1. mesh ---
  char hbuf[32];
  std::snprintf(hbuf, sizeof hbuf, "%g", h);
  const Phase mesh = runProgram({"gmsh", "-3", geo, "-setnumber", "h", hbuf, "-format", "bdf", "-o",
                                 workdir + "/rod_mesh.bdf"},
                                workdir, workdir + "/gmsh.log");
  if (mesh.status != 0) {
    std::fprintf(stderr, "bench_fe_rod: gmsh failed (see %s/gmsh.log)\n", workdir.c_str());
    return 1;
  }
  {
    std::ofstream deck(workdir + "/rod.bdf");
    deck << "$ bench_fe_rod: steel connecting rod, mm-t-s units; the mesh is gmsh's.\n"
            "BEGIN BULK\n"
            "PSOLID  1       1\n"
            "MAT1    1       206000.         0.3     7.85-9\n"
            "INCLUDE 'rod_mesh.bdf'\n"
            "ENDDATA\n";
  }
  const std::string bdf = workdir + "/rod.bdf";
  // The phases hand their results back in files: remove an earlier run's, so that a phase that
  // fails reports nothing instead of that run's numbers (above all ccx's .dat).
  const std::string ftb_out = workdir + "/ftb_modes.txt", ccx_dat = workdir + "/rod_ccx.dat",
                    cb_out = workdir + "/ftb_reduce.txt";
  for (const std::string& stale : {ftb_out, ccx_dat, cb_out})
    std::remove(stale.c_str());

  // --- 2. FTB modes ---
  Phase ftb;
  if (run_modes)
    ftb = inChild([&]() {
      auto t0 = Clock::now();
      ftb::fe::FeModel model = ftb::fe::readBdf(bdf);
      const double read_s = since(t0);
      ftb::fe::toSI(model, ftb::fe::UnitSystem::kMmTonneS);
      t0 = Clock::now();
      ftb::fe::AssemblyOptions ao;
      if (ccx_mass) ao.solid_mass = ftb::fe::MassIntegration::kStiffnessRule;
      const ftb::fe::FeAssembly fe(model, ao);
      const double assembly_s = since(t0);
      ftb::GeneralizedEigenSolver solver(fe.freeStiffness(), fe.freeMass());
      const ftb::EigenResult r = solver.lowest(nev);
      std::ofstream out(ftb_out);
      writeResult(out, "ok", {r.ok() ? 1.0 : 0.0});
      writeResult(out, "dofs", {static_cast<double>(fe.freeDofCount())});
      writeResult(out, "nodes", {static_cast<double>(model.nodes.size())});
      writeResult(out, "elements", {static_cast<double>(model.elements.size())});
      writeResult(out, "read_s", {read_s});
      writeResult(out, "assembly_s", {assembly_s});
      writeResult(out, "factor_s", {r.factor_seconds});
      writeResult(out, "lanczos_s", {r.iterate_seconds});
      writeResult(out, "factor_nnz", {r.factor_nonzeros});
      writeResult(out, "solves", {static_cast<double>(r.operator_applications)});
      writeResult(out, "mass_kg", {fe.totalMass()});
      const Eigen::VectorXd f = r.frequenciesHz();
      writeResult(out, "frequencies_hz", std::vector<double>(f.data(), f.data() + f.size()));
      if (!r.ok()) std::fprintf(stderr, "bench_fe_rod: eigensolver: %s\n", r.message.c_str());
      return r.ok() ? 0 : 1;
    });
  const auto fr = readResults(ftb_out);

  // --- 3. ccx ---
  Phase ccx;
  std::vector<double> f_ccx;
  std::string ccx_memory_source = "wait4";
  if (run_ccx) {
    const ftb::fe::FeModel model = ftb::fe::readBdf(bdf);  // mm-t-s, as ccx is given it
    ftb::fe::test::CcxOptions co;
    co.modes = nev;
    std::ofstream(workdir + "/rod_ccx.inp") << ftb::fe::test::ccxDeck(model, co);
    // The machine's two cores, as CHOLMOD/OpenBLAS use them.
    setenv("OMP_NUM_THREADS", "2", 1);
    setenv("CCX_NPROC_STIFFNESS", "2", 1);
    setenv("CCX_NPROC_EQUATION_SOLVER", "2", 1);
    const bool gnu_time = access("/usr/bin/time", X_OK) == 0;
    const std::string time_log = workdir + "/ccx_time.log";
    if (gnu_time)
      ccx = runProgram({"/usr/bin/time", "-v", "-o", time_log, "ccx", "-i", "rod_ccx"}, workdir,
                       workdir + "/ccx.log");
    else
      ccx = runProgram({"ccx", "-i", "rod_ccx"}, workdir, workdir + "/ccx.log");
    if (gnu_time) {
      std::ifstream tl(time_log);
      std::string line;
      const std::string key = "Maximum resident set size (kbytes):";
      while (std::getline(tl, line))
        if (line.find(key) != std::string::npos)
          ccx.peak_mb = std::atof(line.substr(line.find(key) + key.size()).c_str()) / 1024.0;
      ccx_memory_source = "/usr/bin/time -v";
    }
    std::ifstream dat(ccx_dat);
    std::stringstream text;
    text << dat.rdbuf();
    for (double lambda : ftb::fe::test::parseCcxEigenvalues(text.str()))
      f_ccx.push_back(std::sqrt(std::max(lambda, 0.0)) / (2.0 * M_PI));
  }

  // --- 4. Craig–Bampton ---
  const Phase cb = inChild([&]() {
    auto t0 = Clock::now();
    ftb::fe::FeModel model = ftb::fe::readBdf(bdf);
    const double read_s = since(t0);
    const auto placed = ftb::fe::placeSupernodes(
        model, {ftb::fe::SupernodeSpec::parse("big_end@bore=0,0,0:0,0,1:17:rbe3"),
                ftb::fe::SupernodeSpec::parse("small_end@bore=0,105,0:0,0,1:8.5:rbe3")});
    ftb::fe::toSI(model, ftb::fe::UnitSystem::kMmTonneS);
    ftb::fe::ReductionSettings rs;
    rs.modes = 20;
    const std::string part_file = workdir + "/rod.ftbsm";
    std::remove(part_file.c_str());
    ftb::fe::CacheResult first, second;
    t0 = Clock::now();
    const ftb::fe::ReducedPart p = ftb::fe::loadOrReduce(model, placed, rs, part_file, &first);
    const double total_s = since(t0);
    t0 = Clock::now();
    const ftb::fe::ReducedPart again = ftb::fe::loadOrReduce(model, placed, rs, part_file, &second);
    const double hit_s = since(t0);
    std::ofstream out(cb_out);
    const auto& t = p.timings;
    writeResult(out, "cache",
                {first.status == ftb::fe::CacheResult::Status::kMissing ? 1.0 : 0.0,
                 second.status == ftb::fe::CacheResult::Status::kHit ? 1.0 : 0.0, hit_s,
                 static_cast<double>(std::filesystem::file_size(part_file)) / 1e6});
    writeResult(out, "read_s", {read_s});
    writeResult(out, "total_s", {total_s});
    writeResult(out, "times_s",
                {t.assembly_s, t.partition_s, t.factor_s, t.static_modes_s, t.eigen_s,
                 t.projection_s, t.load_cases_s, t.geometric_s, t.stress_s});
    writeResult(out, "spider_nodes",
                {static_cast<double>(placed[0].spider_nodes.size()),
                 static_cast<double>(placed[1].spider_nodes.size())});
    writeResult(out, "reduced_dofs", {static_cast<double>(p.size())});
    writeResult(out, "surface_nodes", {static_cast<double>(p.surface.nodeCount())});
    const Eigen::VectorXd fi = p.mode_frequencies_hz, ff = p.frequenciesHz();
    writeResult(out, "fixed_interface_hz", std::vector<double>(fi.data(), fi.data() + fi.size()));
    writeResult(out, "free_free_hz", std::vector<double>(ff.data(), ff.data() + ff.size()));
    writeResult(out, "mass_kg", {p.inertia.mass});
    const bool same = again.stiffness == p.stiffness && again.mass == p.mass &&
                      again.surface_stress == p.surface_stress;
    writeResult(out, "cache_identical", {same ? 1.0 : 0.0});
    return first.status == ftb::fe::CacheResult::Status::kMissing &&
                   second.status == ftb::fe::CacheResult::Status::kHit && same
               ? 0
               : 1;
  });
  const auto cr = readResults(cb_out);

  // --- report ---
  const auto it_f = fr.find("frequencies_hz");
  const std::vector<double> f_ftb = it_f == fr.end() ? std::vector<double>{} : it_f->second;
  double max_rel = 0.0;
  int compared = 0;
  for (int k = 6;
       k < nev && k < static_cast<int>(f_ftb.size()) && k < static_cast<int>(f_ccx.size()); ++k) {
    max_rel = std::max(max_rel, std::abs(f_ftb[k] - f_ccx[k]) / f_ccx[k]);
    ++compared;
  }
  std::printf("bench_fe_rod: TET10 rod, h = %g mm: %.0f nodes, %.0f elements, %.0f DOFs, %.4f kg\n",
              h, scalar(fr, "nodes"), scalar(fr, "elements"), scalar(fr, "dofs"),
              scalar(fr, "mass_kg"));
  std::printf("gmsh: %.2f s\n", mesh.wall_s);
  std::printf(
      "FTB  modes (%d = 6 rigid + %d elastic%s): wall %.2f s, peak %.0f MB "
      "[read %.2f, assembly %.2f, factor %.2f (nnz(L) %.3g), Lanczos %.2f s, %.0f solves]\n",
      nev, elastic_modes, ccx_mass ? ", C3D10 mass rule" : "", ftb.wall_s, ftb.peak_mb,
      scalar(fr, "read_s"), scalar(fr, "assembly_s"), scalar(fr, "factor_s"),
      scalar(fr, "factor_nnz"), scalar(fr, "lanczos_s"), scalar(fr, "solves"));
  if (run_ccx)
    std::printf("ccx  *FREQUENCY %d: wall %.2f s, peak %.0f MB (%s)\n", nev, ccx.wall_s,
                ccx.peak_mb, ccx_memory_source.c_str());
  std::printf("mode   FTB [Hz]      ccx [Hz]     rel. diff\n");
  for (int k = 0; k < nev; ++k) {
    const double a = k < static_cast<int>(f_ftb.size()) ? f_ftb[k] : NAN;
    const double b = k < static_cast<int>(f_ccx.size()) ? f_ccx[k] : NAN;
    std::printf("%4d %12.3f  %12.3f  %10.2e\n", k + 1, a, b, k >= 6 ? (a - b) / b : 0.0);
  }
  const double speedup = run_ccx ? ccx.wall_s / ftb.wall_s : NAN;
  if (run_ccx)
    std::printf(
        "speed-up ccx/FTB: %.2f (bar %.1f); max elastic frequency difference %.2e over %d "
        "modes (bar %.0e)\n",
        speedup, kRequiredSpeedup, max_rel, compared, kFrequencyTolerance);
  const auto times = cr.count("times_s") ? cr.at("times_s") : std::vector<double>(9, NAN);
  std::printf(
      "FTB  Craig-Bampton (2 RBE3 bore spiders: %.0f + %.0f nodes, 20 modes -> %.0f DOFs): "
      "wall %.2f s, peak %.0f MB, reduction %.2f s [assembly %.2f, partition %.2f, factor %.2f, "
      "static %.2f, eigen %.2f, projection %.2f, load cases %.2f, K_G %.2f, stress %.2f]\n",
      cr.count("spider_nodes") ? cr.at("spider_nodes")[0] : NAN,
      cr.count("spider_nodes") ? cr.at("spider_nodes")[1] : NAN, scalar(cr, "reduced_dofs"),
      cb.wall_s, cb.peak_mb, scalar(cr, "total_s"), times[0], times[1], times[2], times[3],
      times[4], times[5], times[6], times[7], times[8]);
  const auto cache = cr.count("cache") ? cr.at("cache") : std::vector<double>(4, NAN);
  std::printf("cache: first call %s, second %s in %.3f s (%.1f MB file), part %s\n",
              cache[0] == 1.0 ? "reduced and wrote" : "DID NOT REDUCE",
              cache[1] == 1.0 ? "hit" : "MISSED", cache[2], cache[3],
              scalar(cr, "cache_identical") == 1.0 ? "identical" : "DIFFERENT");
  double max_cb_rel = 0.0;
  int cb_compared = 0;
  if (cr.count("free_free_hz") && !f_ftb.empty()) {
    const auto& ff = cr.at("free_free_hz");
    const auto& fi = cr.at("fixed_interface_hz");
    const double f_cut = fi.empty() ? 0.0 : fi.back();
    std::printf("reduced vs full free-free elastic modes (fixed-interface modes up to %.0f Hz):\n",
                f_cut);
    for (std::size_t k = 6; k < ff.size() && k < f_ftb.size() && k < 16; ++k) {
      const double rel = (ff[k] - f_ftb[k]) / f_ftb[k];
      std::printf("%4zu %12.3f  %12.3f  %10.2e\n", k + 1, ff[k], f_ftb[k], rel);
      max_cb_rel = std::max(max_cb_rel, std::abs(rel));
      ++cb_compared;
    }
  }

  std::ofstream js(workdir + "/bench_fe_rod.json");
  js << "{\"dofs\": " << scalar(fr, "dofs") << ", \"modes\": " << nev
     << ", \"ftb_wall_s\": " << ftb.wall_s << ", \"ftb_peak_mb\": " << ftb.peak_mb
     << ", \"ccx_wall_s\": " << (run_ccx ? ccx.wall_s : 0.0)
     << ", \"ccx_peak_mb\": " << (run_ccx ? ccx.peak_mb : 0.0) << ", \"max_rel_diff\": " << max_rel
     << ", \"ccx_memory_from\": \"" << ccx_memory_source << "\""
     << ", \"reduce_wall_s\": " << cb.wall_s << ", \"reduce_peak_mb\": " << cb.peak_mb
     << ", \"reduction_s\": " << scalar(cr, "total_s")
     << ", \"cb_max_rel_diff_first_10\": " << max_cb_rel << "}\n";

  const bool ok = (!run_modes || ftb.status == 0) && cb.status == 0 &&
                  (!run_ccx || (ccx.status == 0 && compared == elastic_modes &&
                                speedup >= kRequiredSpeedup && max_rel <= kFrequencyTolerance));
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
