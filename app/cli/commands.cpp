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
      {"run", "run every available stage of the pipeline and write the results",
       "usage: soilfabric-cli run [SCENE] [--out DIR]\n"
       "  Runs the pipeline on SCENE (the built-in default scene when omitted) and writes\n"
       "  DIR/scene.json (the complete scene), gsd.json (interval table), packing.json\n"
       "  (packing figures), specimen.h5, particles.csv and intervals.csv.\n"
       "  DIR defaults to ./results. Compaction and analysis are not available yet.\n",
       runRunCommand},
  };
  return table;
}

}  // namespace soilfabric::cli
