#include "cli/commands.hpp"

namespace soilfabric::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"gsd", "print the grading curve's interval table, Cu, Cc and class",
       "usage: soilfabric-cli gsd [SCENE] [--json]\n"
       "  Splits the scene's grading curve into equal-mass intervals and counts the\n"
       "  particles of the specimen (coarse to fine, remainder carried to finer).\n"
       "  SCENE    scene file (JSON); the built-in default scene when omitted\n"
       "  --json   print JSON (diameters in m, masses in kg) instead of a table\n",
       runGsdCommand},
      {"pack", "particle list + sequential packing into a specimen file",
       "usage: soilfabric-cli pack [SCENE] --out SPECIMEN.h5 [--csv DIR] [--json]\n"
       "  Builds the particle list and packs it by sequential trilateration with the\n"
       "  scene's specimen.arrangement (layer-wise | discrete) and specimen.fill\n"
       "  (complete | original). Prints the packing figures (asked versus placed per\n"
       "  interval, porosity and its profile, worst overlap, arrangement measures) and\n"
       "  stores them in SPECIMEN.h5 (/packing).\n"
       "  --csv DIR  also write DIR/particles.csv and DIR/intervals.csv\n"
       "  --json     print the figures as JSON\n",
       runPackCommand},
      {"compact", "oedometric DEM compaction of a packed specimen",
       "usage: soilfabric-cli compact [SCENE] --in SPECIMEN.h5 --out STATE.h5 [--csv DIR]\n"
       "                              [--checkpoint CK.h5 [--checkpoint-every S]]\n"
       "  Compacts the specimen in a rigid box or cylinder cell (fixed base and side\n"
       "  walls) with the top wall as a piston: oedometer.mode \"stress\" servo-controls it\n"
       "  to each stress of oedometer.stages (or oedometer.stress), \"velocity\" drives\n"
       "  it at oedometer.velocity until the stress is reached. Each stage ends when its stress\n"
       "  is held within oedometer.tolerance and the kinetic energy is below\n"
       "  stop.kinetic_energy; time.t_end (or time.steps) is the safety limit.\n"
       "  SCENE      scene file; the scene stored in SPECIMEN.h5 when omitted\n"
       "  --csv DIR  also write DIR/particles.csv, contacts.csv and time_series.csv\n"
       "  --checkpoint CK.h5     resume from CK.h5 if it exists (same scene and specimen),\n"
       "                         and keep CK.h5 up to date while running; removed once\n"
       "                         STATE.h5 is written. A resumed run ends with the same\n"
       "                         bytes as one never stopped.\n"
       "  --checkpoint-every S   seconds of wall-clock between checkpoints (default 300;\n"
       "                         0: at every settling check, every 200 steps)\n"
       "  Exit code 1 (STATE.h5 still written) when the run hit the time limit unsettled.\n",
       runCompactCommand},
      {"analyse", "primary fabric / loose particles of a compacted state",
       "usage: soilfabric-cli analyse --in STATE.h5 [--report REPORT.json] [--csv DIR]\n"
       "                              [--out ANALYSED.h5] [--min-contacts N]\n"
       "                              [--force-threshold F | --relative-threshold R]\n"
       "  A contact carries load when its normal force exceeds the threshold (fabric.*\n"
       "  of the state's scene unless given here: F in N, or R times the mean normal\n"
       "  force); a particle with at least N such contacts (walls included) is primary\n"
       "  fabric (PF), the others are loose (LP). Reports PF/LP by number and mass\n"
       "  overall and per interval, the overlapping zone, coordination numbers, force\n"
       "  statistics, the fabric tensor, the sensitivity to the criterion (threshold\n"
       "  x0.1/x10, N = 3, 4, 5) and the empirical criteria of the grading curve.\n"
       "  --report   REPORT.json (default report.json)\n"
       "  --csv DIR  DIR/particles.csv (with fabric), contacts.csv, fabric_intervals.csv\n"
       "  --out      the state with every particle's class and the report (/analysis)\n",
       runAnalyseCommand},
      {"simulate", "generic DEM on the explicit particles and walls of a scene",
       "usage: soilfabric-cli simulate SCENE --out STATE.h5 [--csv DIR] [--trace T.csv]\n"
       "                               [--trace-contacts C.csv]\n"
       "  Runs the DEM on the scene's particles[] and walls[] (or, with no walls and an\n"
       "  oedometer section, the six container walls) for time.t_end or time.steps, with\n"
       "  time.dt (\"auto\": dt_safety sqrt(m_min/k_max)). STATE.h5 holds the final state,\n"
       "  the contacts and the energy time series.\n"
       "  --trace T.csv            t,id,x,y,z,vx,vy,vz,wx,wy,wz at every output time\n"
       "  --trace-contacts C.csv   t,a,b,fn,ft,overlap at every output time (b < 0: wall -b-1)\n"
       "  --csv DIR                DIR/particles.csv and DIR/contacts.csv of the final state\n"
       "  Contact law: linear spring-dashpot, Coulomb-capped tangential spring, rolling\n"
       "  resistance (contact.beta, contact.eta; beta 0 turns it off).\n",
       runSimulateCommand},
      {"run", "the whole pipeline: pack, compact, analyse, and write every result",
       "usage: soilfabric-cli run [SCENE] [--out DIR]\n"
       "  Runs the four stages on SCENE (the built-in default scene when omitted) and\n"
       "  writes to DIR (default ./results): scene.json (the complete scene), gsd.json,\n"
       "  packing.json, specimen.h5 (packed), state.h5 (compacted, with every particle's\n"
       "  class and the report), report.json, particles.csv, contacts.csv, intervals.csv,\n"
       "  fabric_intervals.csv, time_series.csv, and the pictures packing.png (packed\n"
       "  specimen by size interval), fabric.png (PF/LP with force chains) and chains.png\n"
       "  (a slab through the middle), 1600 x 1200, drawn off-screen. Exit code 1 if the\n"
       "  compaction hit its time limit before settling (everything is still written).\n"
       "  --snapshots on|off   draw the pictures (default on)\n",
       runRunCommand},
      {"snapshot", "off-screen picture of a result file (no display needed)",
       "usage: soilfabric-cli snapshot --in FILE.h5 --png OUT.png [options]\n"
       "  Draws the particles (sphere impostors) and force chains of FILE.h5 through\n"
       "  OSMesa: needs no DISPLAY and no X server. docs/rendering.md has the details.\n"
       "  --width W, --height H      pixels (default 1600 x 1200)\n"
       "  --view iso|front|side|top  camera preset (default iso)\n"
       "  --camera-position X,Y,Z    eye position (m), with --camera-focal X,Y,Z (default\n"
       "                             the specimen centre) and --camera-up X,Y,Z\n"
       "  --zoom Z                   > 1 magnifies\n"
       "  --colour interval|fabric|coordination|force\n"
       "                             default fabric when analysed, else interval\n"
       "  --loose show|fade|hide     loose particles (default fade when analysed)\n"
       "  --chains on|off            force chains (default on when there are contacts)\n"
       "  --chain-relative R         chains above R x the mean normal force (default 1)\n"
       "  --chain-force F            chains above F newtons instead\n"
       "  --chain-radius K           strongest chain radius, K x median particle radius\n"
       "                             (default 0.35); thickness and colour scale with fn\n"
       "  --particle-scale S         spheres at S x their radius (default 1, 0.6 with chains)\n"
       "  --walls outline|planes|off (default outline)\n"
       "  --legend on|off, --axes on|off\n"
       "  --clip x|y|z [--clip-at C] keep particles with centre coordinate <= C (m, default 0)\n"
       "  --slab x|y|z [--slab-at C] [--slab-width W]\n"
       "                             keep particles within W/2 of C (default a quarter of\n"
       "                             the specimen)\n",
       runSnapshotCommand},
      {"export", "CSV tables, or a LAMMPS data file and deck for runs on a cluster",
       "usage: soilfabric-cli export [SCENE] --in FILE.h5 [--lammps DIR] [--csv DIR]\n"
       "  --lammps DIR  FILE.h5 must be a packed specimen. Writes DIR/specimen.data (LAMMPS\n"
       "                data file, atom_style sphere, type = size interval + 1),\n"
       "                DIR/in.oedometer (the oedometric compaction of SCENE, or of the\n"
       "                specimen's own scene, with pair gran/hooke/history, the six cell\n"
       "                walls, the stress servo and the settling check), a copy of FILE.h5\n"
       "                and a manifest. Run it with `lmp -in in.oedometer` or\n"
       "                `mpirun -np N lmp -in in.oedometer` inside DIR (`-var steps N` caps\n"
       "                the run, `-var frames 0` skips the dumps at output times), then\n"
       "                `soilfabric-cli import --lammps DIR`. What LAMMPS cannot reproduce\n"
       "                (rolling resistance) is printed: docs/lammps.md.\n"
       "  --csv DIR     DIR/particles.csv, and contacts.csv and time_series.csv when FILE.h5\n"
       "                holds them\n",
       runExportCommand},
      {"import", "a LAMMPS run of an exported deck, back as a state file for analyse",
       "usage: soilfabric-cli import --lammps DIR --out STATE.h5 [--csv DIR2]\n"
       "                             [--atoms FILE.dump --contacts FILE.dump]\n"
       "  Reads the final dumps the exported deck wrote in DIR (or the given dump files,\n"
       "  e.g. a frame of DIR/dumps), the specimen copy and the manifest, and writes a\n"
       "  state file as `compact` does: particles, grain and wall contacts with their\n"
       "  forces, walls and the time series of DIR/series.txt. `analyse --in STATE.h5`\n"
       "  then classifies it.\n"
       "  --csv DIR2  also DIR2/particles.csv, contacts.csv and time_series.csv\n",
       runImportCommand},
      {"study", "the original study: presets x arrangements x fills x seeds, tables and figures",
       "usage: soilfabric-cli study [--out DIR] [--seeds N] [--scale S] [--presets LIST]\n"
       "                            [--arrangements LIST] [--fills LIST] [--t-end T]\n"
       "                            [--loading dynamic|quasi-static] [--figures on|off]\n"
       "                            [--tables-only]\n"
       "  Packs, compacts and analyses every case of the original study: the grading\n"
       "  presets ng-cu2.0, ng-cu2.5, wg-cu3.0, wg-cu3.5 x layer-wise and discrete x\n"
       "  original and complete fill x seeds 1..N, each with the preset's parameters. A\n"
       "  run is kept in DIR/runs/NAME/ (scene.json, specimen.h5, state.h5, report.json,\n"
       "  run.json; checkpoint.h5 while it compacts), so an interrupted study resumes\n"
       "  where it stopped, within a run too. Writes\n"
       "  study_runs.csv, study_summary.csv (mean and standard deviation over seeds),\n"
       "  study_contributions.csv, study.md and the figures pf_number_vs_cu.png,\n"
       "  pf_mass_vs_cu.png, overlap_zone_vs_cu.png and contributions_PRESET.png.\n"
       "  --out DIR        (default ./study)\n"
       "  --seeds N        seeds 1..N per case (default 3); A-B for seeds A..B, to share\n"
       "                   the seeds among machines (copy their runs/ into one DIR)\n"
       "  --scale S        container edges x S (default 1: the presets' 20 mm box)\n"
       "  --presets LIST   comma-separated subset of the presets\n"
       "  --arrangements   layer-wise,discrete (default both)\n"
       "  --fills          original,complete (default both)\n"
       "  --t-end T        time limit of every compaction (s), instead of the presets'\n"
       "  --loading L      dynamic (the presets'), or quasi-static: each stage first\n"
       "                   minimised onto its load; faster, another K0 (docs/analysis.md)\n"
       "  --tables-only    run nothing: the tables and figures of the runs finished in\n"
       "                   DIR, the unfinished ones listed\n"
       "  A finished run is reused only if made with the same scene.\n"
       "  The full study at scale 1 takes days on a 2-core machine: docs/study.md.\n",
       runStudyCommand},
  };
  return table;
}

}  // namespace soilfabric::cli
