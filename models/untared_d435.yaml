# The default cell (models/cell.yaml) with an untared D435: the depth scale bias of the one
# out-of-box unit that facts.md ("RealSense D435") cites, 980.7 mm read for 1000 mm (calvert.ch,
# 2018): -1.93 %. A worst case, not a typical unit, and measured at 1 m: a bias from a disparity
# offset grows as Z^2, so that unit would be about -0.7 % at the cell's 0.37 m range. Kept at the
# measured -1.93 % to show what an untared camera at its worst does to each method
# (rigidcal bench --config models/untared_d435.yaml; docs/benchmarks.md, "An untared camera").
# Every other knob keeps models/cell.yaml's value.
noise:
  depth_scale_bias: -0.0193
