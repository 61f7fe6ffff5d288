#include "app/compaction_cli.hpp"

#include "app/shape_cli.hpp"

namespace rdem {

void addCompactionOptions(CLI::App& c, CompactionOptions& o, bool withAlphaList) {
  addShapeOptions(c, o.shape, /*withAlpha=*/false);
  c.get_option("--shape")->default_str("sphere");
  if (withAlphaList) {
    c.add_option("--alpha", o.alphas, "aspect ratios (L+d)/d >= 1, comma-separated")->delimiter(',')->required();
    c.add_option("--seeds", o.seeds, "random seeds, comma-separated (one run per alpha and seed)")
        ->delimiter(',')
        ->capture_default_str();
  } else {
    c.add_option("--alpha", o.alpha, "aspect ratio (L+d)/d >= 1 (hexapod, pentagon, spherocylinder)")
        ->capture_default_str();
    c.add_option("--seed", o.seed, "random seed (placement, orientations, initial velocities)")->capture_default_str();
  }
  c.add_option("--np", o.np, "number of grains Np")->capture_default_str();
  c.add_option("--mu", o.mu, "friction coefficient (eq. 3)")->capture_default_str();
  c.add_option("--friction-rule", o.frictionRule,
               "f_t at the Coulomb threshold: paper (eq. 3, against the sliding velocity) or spring (along it)")
      ->capture_default_str();
  c.add_option("--contact-handover", o.contactHandover,
               "blend (contacts appear and vanish with zero weight) or paper (eq. 1 on every elementary contact)")
      ->capture_default_str();
  c.add_option("--en", o.en, "normal restitution coefficient e_n in (0, 1] (eq. 2)")->capture_default_str();
  c.add_option("--pressure", o.pressure, "confining pressure p (grain density is 1)")->capture_default_str();
  c.add_option("--stiffness-level", o.stiffnessLevel, "k_n / (p d); >= 1e3 keeps grains effectively rigid")
      ->capture_default_str();
  c.add_option("--stiffen", o.stiffen,
               "once the criterion holds, the contacts this many times stiffer (dt / sqrt of it) and the criterion "
               "again: the packing's rigid-grain limit (1: no stiffening phase)")
      ->capture_default_str();
  c.add_option("--threads", o.threads, "OpenMP threads for every stage of the step (the result does not depend on it)")
      ->capture_default_str();
  c.add_option("--max-steps", o.maxSteps, "stop after this many steps if the energy criterion has not")
      ->capture_default_str();
  c.add_flag("--quiet", o.quiet, "no progress line and no summary on stdout");
  c.add_flag("--periodic", o.periodic,
             "compact in a pressure-controlled triply periodic cell instead of the membrane (no wall: the packing's "
             "bulk everywhere)");
  c.add_option("--out", o.outDirectory, "output directory")->capture_default_str();
  c.add_option("--initial-packing-fraction", o.initialPackingFraction,
               "packing fraction of the initial random state (0: min(0.3, 0.6 x the shape's bounding-sphere filling))")
      ->capture_default_str();
  c.add_option("--membrane-mass", o.membraneMassRatio,
               "fictitious mass M of eq. 6 / total grain mass (0: automatic, see README)")
      ->capture_default_str();
  c.add_option("--membrane-speed-limit", o.membraneSpeedLimit,
               "terminal speed of the membrane's optional damping / (d sqrt(k_n/m)); 0: eq. 6 undamped")
      ->capture_default_str();
  c.add_option("--viscous-damping", o.viscousDamping,
               "background drag rate on the grains' motion / (sqrt(p / density) / d); 0: contact dashpots only")
      ->capture_default_str();
  c.add_option("--skin", o.skinRatio,
               "Verlet skin / R: the lists are rebuilt when the two largest displacements exceed it "
               "(0: automatic, see README); results do not depend on it")
      ->capture_default_str();
  c.add_option("--initial-speed", o.initialSpeed, "largest initial grain speed / sqrt(p / density)")
      ->capture_default_str();
  c.add_option("--dt-fraction", o.timeStepFraction,
               "time step / shortest collision time; 0: 0.08 for shapes without faces, 0.04 with faces")
      ->capture_default_str();
  c.add_option("--ke-ratio", o.kineticRatio, "stop when E_kin < this x E_el ...")->capture_default_str();
  c.add_option("--elastic-tolerance", o.elasticTolerance, "... and E_el varied less than this (relative) ...")
      ->capture_default_str();
  c.add_option("--window", o.window, "... over this many steps")->capture_default_str();
  c.add_option("--sample-every", o.sampleEvery, "steps between energy samples and time-series rows")
      ->capture_default_str();
  c.add_option("--checkpoint-every", o.checkpointEvery,
               "steps between two checkpoints in DIR/checkpoint.bin (0: none); one is also written at the end")
      ->capture_default_str();
  c.add_option("--progress-interval", o.progressInterval, "seconds between two progress lines in a log or a pipe")
      ->capture_default_str();
  c.add_option("--vtk-every", o.vtkEvery, "steps between VTK frames in DIR/vtk, also at step 0 and the end (0: none)")
      ->capture_default_str();
  c.add_option("--vtk-resolution", o.vtkResolution, "segments around a grain's spheres and cylinders in VTK frames")
      ->capture_default_str();
  c.add_option("--core-margin", o.coreMargin,
               "phi_core, Z, Zc are measured in the ball of radius R - margin x (grain bounding diameter)")
      ->capture_default_str();
}

}  // namespace rdem
