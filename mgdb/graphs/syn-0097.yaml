id: syn-0097
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21933030649652116, volume: 0.20276860154160767,
  height: 0.242821268697456}
- {id: 1, label: ARM_B, length: 0.16283648355271588, volume: 0.13213780084945728,
  height: 0.7063119457485654}
- {id: 2, label: LOWBODY, length: 0.011401664339337574, volume: 0.019191442504325938,
  height: 0.5367762128325507}
- {id: 3, label: BODY, length: 0.09101457248059384, volume: 0.18310523831996223, height: 0.6423122065727699}
- {id: 4, label: HEAD, length: 0.08659553289772716, volume: 0.11420481359131665, height: 0.8931924882629106}
- {id: 5, label: LOWBODY, length: 0.011803871507547244, volume: 0.01510146295422369,
  height: 0.5211267605633804}
- {id: 6, label: ARM_A, length: 0.2047246605159159, volume: 0.15526191599811232, height: 0.6988598256203888}
- {id: 7, label: LEG_A, length: 0.2122929082096414, volume: 0.17822872424099415, height: 0.24160346695557963}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
