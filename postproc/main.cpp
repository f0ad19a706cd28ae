// pendular-post: run files → the numbers of the paper (docs/post-processing.md).
//   summary   per triaxial run: confinement, smoothed peak deviator, ε1 at peak, friction
//             angle sin Φ = (σ1 − σ3)/(σ1 + σ3) at peak; with --sample, the porosity after
//             compaction of the shared sample.
//   envelope  the Mohr-Coulomb envelope (Φ, c with standard errors, residuals, R²) through
//             the peak states of one group of runs; with --phi, c for a fixed Φ.
//   campaign  every run's peak state, the runs grouped by (state, suction, branch), an
//             envelope per group, c, K_m at peak and <Fcap> against Sr, and the
//             drying/wetting comparison, as CSV and JSON tables in --out DIR.
//   swcc      soil-water characteristic curve of suction-path runs.
//   accuracy  the accuracy-cost study: each run's knob (read from its scene against the
//             reference of its state), errors against the reference, wall times, envelopes
//             and the cheapest settings within a tolerance (postproc/accuracy.hpp).
// Exit status: 0 success, 2 bad input (a file, dataset or option; the message names it),
// 1 anything else.
#include "app/build_info.hpp"
#include "postproc/accuracy.hpp"
#include "postproc/campaign.hpp"
#include "postproc/errors.hpp"
#include "postproc/mohr_coulomb.hpp"
#include "postproc/run_summary.hpp"
#include "postproc/stage_series.hpp"
#include "postproc/swcc.hpp"
#include "postproc/tables.hpp"
#include "runfile/h5file.hpp"
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <numbers>
#include <optional>

namespace {
using namespace pendular;

int summary(const std::string& sample, const std::vector<std::string>& runs,
            const post::RunOptions& o) {
  // Every file read and checked before the first line is printed: a refusal prints no table.
  std::optional<post::StageSeries> compaction;
  if (!sample.empty()) {
    const runfile::RunReader r(sample);
    if (!r.finished())
      throw post::InputError("'" + sample + "' attribute 'status' is '" + r.status() +
                             "': only completed (or step_limit) runs are post-processed");
    compaction = post::read_stage(r, "compact");
  }
  std::vector<post::RunSummary> summaries;
  for (const std::string& path : runs) summaries.push_back(post::summarise_run(path, o));
  if (compaction) {
    const post::StageSeries& c = *compaction;
    std::printf("sample %s: porosity after compaction %.4f (σ = %.4g kPa, coordination %.2f)\n",
                sample.c_str(), c.at("porosity").back(), c.at("p").back() / 1e3,
                c.at("coordination").back());
  }
  // Columns sized to their cells (post::aligned_text): run paths have any length.
  const auto number = [](const char* format, double v) {
    char s[32];
    std::snprintf(s, sizeof s, format, v);
    return std::string(s);
  };
  std::vector<std::vector<std::string>> rows;
  for (const post::RunSummary& p : summaries) {
    const double phi =
        std::asin((p.sigma1_peak - p.sigma3_peak) / (p.sigma1_peak + p.sigma3_peak)) * 180 /
        std::numbers::pi;
    rows.push_back({p.path, p.key.label(), number("%.3f", p.confinement / 1e3),
                    number("%.3f", p.q_peak / 1e3), number("%.4f", p.eps1_peak),
                    number("%.2f", phi), p.peak_found ? "yes" : "NONE"});
  }
  std::fputs(
      post::aligned_text({"run", "group", "sigma3_kPa", "qpeak_kPa", "eps1", "phi_deg", "peak"},
                         rows, {false, false, true, true, true, true, true})
          .c_str(),
      stdout);
  return 0;
}

// Runs still hardening at the end have no peak state: they are listed and left out of
// the fit (flagged, never given their last value).
int envelope(const std::vector<std::string>& runs, const post::RunOptions& o,
             const double* fixed_phi) {
  std::vector<post::RunSummary> summaries; // every file checked before anything is printed
  for (const std::string& path : runs) summaries.push_back(post::summarise_run(path, o));
  std::vector<std::string> used, excluded;
  std::vector<post::PeakState> states;
  std::optional<post::GroupKey> key;
  for (const post::RunSummary& p : summaries) {
    const std::string& path = p.path;
    if (key && !(*key == p.key))
      throw post::InputError("envelope: '" + path + "' is in group '" + p.key.label() +
                             "', the runs before it in group '" + key->label() +
                             "'; an envelope is fitted to one group (pendular-post campaign "
                             "groups runs itself)");
    key = p.key;
    if (!p.peak_found) {
      excluded.push_back(path);
      continue;
    }
    used.push_back(path);
    states.push_back({p.sigma1_peak, p.sigma3_peak});
  }
  // Both fits before any table is printed: a refusal leaves no partial result behind.
  const post::EnvelopeFit f = post::fit_mohr_coulomb(states);
  std::optional<post::FixedPhiFit> g;
  if (fixed_phi) g = post::fit_cohesion_fixed_phi(states, *fixed_phi);
  for (const std::string& path : excluded)
    std::printf("excluded %s: no peak (still hardening at the end of the test)\n", path.c_str());
  std::printf("group: %s\n", key->label().c_str());
  std::printf("%-48s %10s %10s %10s %10s %12s\n", "run", "sigma3_kPa", "sigma1_kPa", "s_kPa",
              "t_kPa", "residual_kPa");
  for (std::size_t i = 0; i < used.size(); ++i) {
    const post::PeakState& st = states[i];
    std::printf("%-48s %10.3f %10.3f %10.3f %10.3f %12.4f\n", used[i].c_str(), st.sigma3 / 1e3,
                st.sigma1 / 1e3, 0.5 * (st.sigma1 + st.sigma3) / 1e3,
                0.5 * (st.sigma1 - st.sigma3) / 1e3, f.residuals[i] / 1e3);
  }
  if (f.has_uncertainty)
    std::printf("envelope: phi = %.3f +- %.3f deg, c = %.4f +- %.4f kPa (+-1 standard error, "
                "%zu runs, %zu dof), R^2 = %.6f\n",
                f.phi_deg, f.phi_se_deg, f.c / 1e3, f.c_se / 1e3, f.n, f.dof, f.r_squared);
  else
    std::printf("envelope: phi = %.3f deg, c = %.4f kPa (2 runs: the line through them is exact; "
                "no uncertainty can be estimated)\n",
                f.phi_deg, f.c / 1e3);
  if (g) {
    if (g->has_uncertainty)
      std::printf("cohesion with phi fixed at %.3f deg: c = %.4f +- %.4f kPa (%zu runs, %zu dof)\n",
                  g->phi_deg, g->c / 1e3, g->c_se / 1e3, g->n, g->dof);
    else
      std::printf("cohesion with phi fixed at %.3f deg: c = %.4f kPa (1 run: exact, no "
                  "uncertainty can be estimated)\n",
                  g->phi_deg, g->c / 1e3);
  }
  return 0;
}

int campaign(const std::vector<std::string>& runs, const std::string& out,
             const post::CampaignOptions& o, bool quiet) {
  std::vector<post::RunSummary> summaries;
  for (const std::string& path : runs) summaries.push_back(post::summarise_run(path, o.run));
  const post::Campaign c = post::analyse_campaign(std::move(summaries), o);
  post::write_campaign(c, out);
  for (const std::string& w : c.warnings)
    std::fprintf(stderr, "pendular-post: warning: %s\n", w.c_str());
  if (quiet) return 0;
  std::printf("%zu runs, %zu groups -> %s/\n", c.runs.size(), c.groups.size(), out.c_str());
  for (const post::GroupResult& g : c.groups) {
    std::printf("  %-20s %2zu runs, %2zu peaks: ", g.key.label().c_str(), g.runs.size(),
                g.peak_runs.size());
    if (!g.fit)
      std::printf("no envelope (%s)", g.message.c_str());
    else if (g.fit->has_uncertainty)
      std::printf("phi = %.2f +- %.2f deg, c = %.3f +- %.3f kPa, R^2 = %.4f", g.fit->phi_deg,
                  g.fit->phi_se_deg, g.fit->c / 1e3, g.fit->c_se / 1e3, g.fit->r_squared);
    else
      std::printf("phi = %.2f deg, c = %.3f kPa (2 points: exact, no uncertainty)", g.fit->phi_deg,
                  g.fit->c / 1e3);
    if (g.fixed) std::printf("; c(phi = %.2f) = %.3f kPa", c.dry_phi_deg, g.fixed->c / 1e3);
    if (g.key.state == "wet") std::printf("; Sr = %.3g %%", g.sr_start.mean);
    std::printf("\n");
  }
  return 0;
}

// Runs a command, mapping bad input (named in the message) to exit status 2.
int guarded(const std::function<int()>& f) {
  try {
    h5::QuietErrors quiet; // the reader reports failures itself, in one line
    return f();
  } catch (const post::InputError& e) {
    std::cerr << "pendular-post: " << e.what() << "\n";
    return 2;
  } catch (const h5::Error& e) { // not HDF5, not a run file, unknown format_version, no dataset
    std::cerr << "pendular-post: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) { // a fit refused (too few states, ...)
    std::cerr << "pendular-post: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pendular-post: " << e.what() << "\n";
    return 1;
  }
}

void add_run_options(CLI::App* cmd, post::RunOptions& o) {
  cmd->add_option("--window", o.window, "moving-average window for the peak (series rows)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--residual-fraction", o.residual_fraction,
                  "residual q: mean over this last fraction of the axial-strain range")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
}
int post_main(int argc, char** argv) {
  CLI::App app{"pendular-post: post-processing of pendular run files"};
  app.set_version_flag("--version", pendular::version_line("pendular-post"),
                       "print the code version, build type and instruction set, and exit");
  app.require_subcommand(1);
  int code = 0;
  std::string sample;
  std::vector<std::string> runs;
  post::RunOptions run_options;

  CLI::App* s = app.add_subcommand("summary", "peak deviator and friction angle per triaxial run");
  s->add_option("runs", runs, "run.h5 files with a triaxial stage")
      ->required()
      ->check(CLI::ExistingFile);
  s->add_option("--sample", sample, "run.h5 of the compaction run")->check(CLI::ExistingFile);
  add_run_options(s, run_options);
  s->callback([&] { code = guarded([&] { return summary(sample, runs, run_options); }); });

  double phi_deg = 0.0;
  CLI::App* e = app.add_subcommand(
      "envelope", "Mohr-Coulomb envelope (phi, c, standard errors) through the runs' peak states");
  e->add_option("runs", runs, "run.h5 files of one group (state, suction, branch)")
      ->required()
      ->check(CLI::ExistingFile);
  add_run_options(e, run_options);
  CLI::Option* phi_opt =
      e->add_option("--phi", phi_deg, "also fit c with the friction angle fixed (deg, e.g. dry)");
  e->callback([&] {
    code =
        guarded([&] { return envelope(runs, run_options, phi_opt->count() ? &phi_deg : nullptr); });
  });

  std::string out;
  bool quiet = false;
  double dry_phi = 0.0;
  CLI::App* c = app.add_subcommand(
      "campaign", "campaign tables (CSV, JSON): peaks, envelopes per group, c, Km and <Fcap> "
                  "against Sr, drying/wetting comparison");
  c->add_option("runs", runs, "run.h5 files with a triaxial stage (any groups)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--out", out, "directory for the tables (created if missing)")->required();
  add_run_options(c, run_options);
  CLI::Option* dry_phi_opt =
      c->add_option("--dry-phi", dry_phi,
                    "friction angle (deg) for the wet groups' fixed-phi cohesion "
                    "(default: the campaign's dry envelope)");
  dry_phi_opt->check(CLI::Range(0.0, 89.999));
  c->add_flag("-q,--quiet", quiet, "no summary on stdout (warnings still on stderr)");
  c->callback([&] {
    code = guarded([&] {
      post::CampaignOptions o;
      o.run = run_options;
      if (dry_phi_opt->count()) o.dry_phi_deg = dry_phi;
      return campaign(runs, out, o, quiet);
    });
  });

  std::string swcc_out;
  CLI::App* w = app.add_subcommand(
      "swcc", "soil-water characteristic curve of suction-path runs: one CSV row per level");
  w->add_option("runs", runs, "run.h5 files with a suction_path stage")
      ->required()
      ->check(CLI::ExistingFile);
  w->add_option("--out", swcc_out, "CSV file to write (FILE.part, then renamed)")->required();
  w->callback([&] {
    code = guarded([&] {
      std::vector<post::Record> rows;
      for (const std::string& r : runs)
        for (post::Record& row : post::swcc_rows(r)) rows.push_back(std::move(row));
      post::write_atomically(swcc_out, post::csv_text(post::swcc_columns(), rows));
      return 0;
    });
  });

  std::vector<std::string> references;
  std::string accuracy_out;
  double tolerance = 0.02;
  bool accuracy_quiet = false;
  CLI::App* a = app.add_subcommand(
      "accuracy", "accuracy-cost study: error of each knob value against the reference, wall "
                  "time, envelopes, cheapest settings within the tolerance");
  a->add_option("runs", runs, "run.h5 files of the study (the references among them)")
      ->required()
      ->check(CLI::ExistingFile);
  a->add_option("--reference", references, "the reference run of a state (dry, wet; repeat)")
      ->required()
      ->allow_extra_args(false); // one file per --reference: not the positional runs
  a->add_option("--out", accuracy_out, "directory for the tables (created if missing)")->required();
  a->add_option("--tolerance", tolerance, "largest relative error of a recommended setting")
      ->check(CLI::Range(1e-9, 1.0))
      ->capture_default_str();
  add_run_options(a, run_options);
  a->add_flag("-q,--quiet", accuracy_quiet, "no tables on stdout");
  a->callback([&] {
    code = guarded([&] {
      std::vector<post::AccuracyRun> read;
      for (const std::string& r : runs) read.push_back(post::read_accuracy_run(r, run_options));
      const post::AccuracyStudy study =
          post::analyse_accuracy(std::move(read), references, tolerance);
      post::write_accuracy(study, accuracy_out);
      if (!accuracy_quiet)
        std::printf("%zu runs, %zu knob values -> %s/ (accuracy.md: the tables)\n",
                    study.runs.size(), study.points.size(), accuracy_out.c_str());
      return 0;
    });
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    return app.exit(err) == 0 ? 0 : 2;
  }
  return code;
}
} // namespace

// Nothing escapes main: an error no command caught is one line and exit 1, never an abort.
int main(int argc, char** argv) {
  try {
    return post_main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "pendular-post: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "pendular-post: unexpected error (not a standard exception)\n";
  }
  return 1;
}
