id: syn-4430
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2790
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2790
nodes:
- {id: 0, label: LEG_A, length: 0.2527229277051847, volume: 0.25471319695146405, height: 0.2623192410426451}
- {id: 1, label: LOWBODY, length: 0.0676519122792348, volume: 0.1837144003208985,
  height: 0.6558441558441558}
- {id: 2, label: LEG_B, length: 0.24432128734074268, volume: 0.23318625484690464,
  height: 0.2674571805006586}
- {id: 3, label: HEAD, length: 0.08518988669110109, volume: 0.12194143602085838, height: 0.8896103896103895}
- {id: 4, label: BODY, length: 0.012159145199174702, volume: 0.021660649819494584,
  height: 0.7647907647907647}
- {id: 5, label: ARM_B, length: 0.17305524695532473, volume: 0.08517181441369166,
  height: 0.7445887445887448}
- {id: 6, label: ARM_A, length: 0.16489959382923747, volume: 0.09961224762668805,
  height: 0.8023585609792506}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
