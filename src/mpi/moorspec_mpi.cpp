// moorspec-mpi: one batch spread over MPI ranks (issue 12, docs/scale-out.md).
//
//   mpirun -n R moorspec-mpi DESIGN --cases CASES.(csv|json) --out RESULTS.(csv|json)
//          [--hydro STEM|DIR] [--criteria CRIT.json] [--threads T]
//
// Rank r runs shard r+1/R of the cases (the same interleaved split as `moorspec batch --shard`),
// formats its rows exactly as a shard file, and rank 0 gathers the texts and merges them with
// the library's shard merge: the file is byte-identical to the serial `moorspec batch` run.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "moorspec/batch/results.hpp"
#include "moorspec/batch/session.hpp"

using namespace moorspec;

namespace {

// Gathers one string per rank on rank 0 (lengths first, then the bytes).
std::vector<std::string> gather_texts(const std::string& mine, int rank, int size) {
  const int length = static_cast<int>(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += lengths[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  if (rank == 0)
    for (int r = 0; r < size; ++r)
      out.emplace_back(all.data() + offsets[static_cast<std::size_t>(r)], static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)]));
  return out;
}

int run(int argc, char** argv, int rank, int size) {
  CLI::App app{"moorspec-mpi: one batch over MPI ranks (shard per rank, merged on rank 0)"};
  std::string design, cases, out, hydro, criteria;
  int threads = 1;
  app.add_option("design", design, "berth design file (JSON)")->required();
  app.add_option("--cases", cases, "case file .csv or .json")->required();
  app.add_option("--out", out, "result file .csv or .json (written by rank 0)")->required();
  app.add_option("--hydro", hydro,
                 "hydro database stem or directory (default: MOORSPEC_HYDRO, else the design file's \"hydro\" field, "
                 "else <prefix>/share/moorspec/hydro, as `moorspec batch`)");
  app.add_option("--criteria", criteria, "criteria file");
  app.add_option("--threads", threads, "threads per rank");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank == 0) app.exit(e);
    return e.get_exit_code() == 0 ? 0 : 2;
  }
  batch::BatchJob job;
  job.design_file = design;
  job.cases_file = cases;
  job.criteria_file = criteria;
  job.shard = {rank + 1, size};
  job.options.hydro = hydro;  // empty: the search path of every command (BatchJob::options)
  job.options.threads = threads;
  const bool csv = out.size() > 4 && out.compare(out.size() - 4, 4, ".csv") == 0;
  if (!csv && !(out.size() > 5 && out.compare(out.size() - 5, 5, ".json") == 0))
    throw InputError("<command line>", "--out", "the result file must end in .csv or .json");
  const batch::BatchSession session(job);
  const auto outcomes = session.run();
  const std::string mine = csv ? batch::results_csv(session.runner(), outcomes)
                               : batch::json_text(batch::results_json(session.runner(), session.context(), outcomes));
  const auto texts = gather_texts(mine, rank, size);
  if (rank == 0) {
    std::vector<std::pair<std::string, std::string>> named;
    for (int r = 0; r < size; ++r) named.emplace_back("rank" + std::to_string(r) + (csv ? ".csv" : ".json"), texts[static_cast<std::size_t>(r)]);
    batch::write_text_file(out, batch::merge_result_texts(named));
    std::cout << session.cases().size() << " cases on " << size << " ranks; results in " << out << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int status = 0;
  try {
    status = run(argc, argv, rank, size);
  } catch (const std::exception& e) {
    // Every rank reads the same files, so every rank fails alike; rank 0 says it once.
    if (rank == 0) std::cerr << "moorspec-mpi: " << e.what() << "\n";
    status = dynamic_cast<const InputError*>(&e) || dynamic_cast<const ModelError*>(&e) ? 2 : 3;
    MPI_Abort(MPI_COMM_WORLD, status);
  }
  MPI_Finalize();
  return status;
}
