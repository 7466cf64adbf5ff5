# Declared precision of the figure marks that draw what the method does not determine
# (reader: replicate.figures_common.load_precision; rule: replicate.figures_common.save).
#
# The figure rule: a committed figure (PNG, PDF) is rewritten only when what it draws has
# changed. Every mark (line vertices, collection offsets and paths, patches, images, texts)
# is recorded in pixels of the PNG beside the files (<name>.marks.json.gz). A new drawing that
# moves no mark by more than 0.5 px, changes no RGBA channel by more than 0.5/255 and no text,
# style or count leaves the committed files byte for byte as they are; anything more rewrites
# them, so it shows in `git status`. The comparison is always against the committed record,
# so changes below the precision never add up.
#
# This file declares a coarser precision for marks with gid "valley" (set by the figure
# modules: the curves, maps and statistics of a searched optimum, which is one member of a
# flat valley of equal J2 - issue 24's measurement; and what is computed from it) and gid
# "spread" (the range over a near-optimal set of such members, a sample statistic). Every other
# mark of these figures, and every mark of every other figure, keeps 0.5 px and 0.5/255.
#
# Criterion (chosen after the measurement, so it is a declared tolerance, not a test): declared = 3 x the largest change
# measured between the builds of `measured_on` (the environment's kernel against each other
# environment), rounded up to one significant digit, and never below the default. px in pixels
# of the PNG (savefig.dpi 150); colour in RGBA units (0..1); text_rtol: relative change of a
# number a declared text prints; path: a line is an optimizer's path, whose length and last
# abscissa are not determined (only its first point and the height of its last are compared).
# tests/test_figure_precision.py checks each entry against the figure modules.

measured_on: "commit 8f3abed built three times on one machine (DAG, one thread per job): OpenBLAS 0.3.30 Haswell kernel with OPENBLAS_L2_SIZE=512 (the environment's), both OPENBLAS variables unset (SkylakeX), and NPY_DISABLE_CPU_FEATURES='X86_V4 AVX512_ICL AVX512_SPR' (NumPy's AVX-512 dispatch off); every figure drawn from each results tree with the code of this file's commit"
figures:
  forbes2011/fig2_5_7:
    valley:
      px: 40
      reason: "gain, phase and Re g of the re-optimized Ritz n = 1..5, third-order, full-order and H2 controllers: the Ritz n = 3..5 optima are SLSQP solutions on an SPR grid the exchange method refines along its path, and differ by up to 3 % in (h, a) at J2 equal to 1e-6 (bench_kernels: H-inf differences 5e-3..1e-2)"
      measured: {unset: 12.0, npy-noavx512: 12.0}
  forbes2011/fig9_11_13:
    valley:
      px: 80
      reason: "max singular value and min Hermitian part of the Table 4 re-optimized, decoupled and full-order two-link controllers: flat-valley optima (bench_kernels: H-inf differences 1e-4..1.4e-2); the largest move is the full-order min Hermitian part where it nears zero, which the symlog scale (linthresh 1e-6 N s/m) magnifies"
      measured: {unset: 23.9, npy-noavx512: 11.8}
  forbes2011/robustness_map:
    valley:
      px: 7
      colour: 0.1
      reason: "J2 over the (EI, tip mass) grid of the Ritz n = 5, third-order, full-order and H2 optima, and the colour scales (min to 95th percentile) and colour-bar ticks they set: designs of equal nominal J2 differ off nominal (issue 24 item 2)"
      measured: {unset: {px: 1.49, colour: 0.021}, npy-noavx512: {px: 2.03, colour: 0.0314}}
    spread:
      px: 0.5
      colour: 1
      text_rtol: 0.7
      reason: "the bottom row, (hi - lo) / lo of J2 per cell over the near-optimal set of each searched optimum (results/forbes2011/design_spread), and the largest value its titles print: the range of 6 or 7 members of a flat valley is a sample statistic, and each kernel's searches land on other members, so a cell's width moves by up to a decade where it is near the band (colour 0.34 on the fixed log scale) and the largest by 21 %. Its geometry, scale, ticks and every other text are held to the default; its colours are not held (colour 1), its printed largest value to 70 %. Measured at commit fd4b343 (the spread row is newer than measured_on): each environment's results drawn with this file's code"
      measured: {unset: {px: 0.0, colour: 0.336, text_rtol: 0.21}, npy-noavx512: {px: 0.0, colour: 0.28, text_rtol: 0.21}}
  forbes2011/weights_robustness:
    valley:
      px: 0.5
      colour: 0.02
      reason: "the off-nominal J2 maps of the full-order optimum under each weight set: a flat-valley design"
      measured: {unset: {px: 0.02, colour: 0.00594}, npy-noavx512: {px: 0.02, colour: 0.00594}}
  forbes2011/table4_order:
    valley:
      px: 0.5
      text_rtol: 0.004
      reason: "the re-optimized Table 4 J2 curves and the legend entries that print the J2 of the full-order and decoupled optima to 0.1: the eq. (7) full-order J2 moves by 1.7e-4 between kernels and printed 76.6 on one, 76.5 on the other (one unit of the last digit, 1.3e-3)"
      measured: {unset: {px: 0.06, text_rtol: 0.0013}, npy-noavx512: {px: 0.01, text_rtol: 0.0}}
  robustness/montecarlo:
    valley:
      px: 11
      reason: "P(stable), alpha and cost statistics over the sampled plants of the Forbes 2011 single-link and two-link optima (flat valleys); their axis ranges follow the samples"
      measured: {unset: 2.69, npy-noavx512: 3.63}
  synthesis/spr_h2_history:
    valley:
      px: 40
      path: true
      reason: "the sequential-LMI iterations (cold and warm): the path through a flat valley has no determined length; the cold run ends within J2_BAND (1e-4) of its kernel twin, which the relative-excess panel (log scale, excess ~3e-3) magnifies to ~10 px"
      measured: {unset: 4.48, npy-noavx512: 13.3}
