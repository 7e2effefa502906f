id: syn-4324
topology: ARM*2+BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 750
nodes:
- {id: 0, label: LEG_B, length: 0.26413741140278857, volume: 0.20321600405165868,
  height: 0.2531736281736281}
- {id: 1, label: LOWBODY, length: 0.09813832681525717, volume: 0.18207141048366676,
  height: 0.6556869369369369}
- {id: 2, label: LEG_A, length: 0.25106365460450303, volume: 0.23145100025322868,
  height: 0.2531736281736281}
- {id: 3, label: ARM_B, length: 0.1551189801003714, volume: 0.09255507723474297, height: 0.6886486486486487}
- {id: 4, label: BODY, length: 0.10655582276071021, volume: 0.1739680931881489, height: 0.8910969793322733}
- {id: 5, label: ARM_A, length: 0.12498580431636964, volume: 0.11673841478855408,
  height: 0.6721194879089616}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
