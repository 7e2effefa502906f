id: syn-1775
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.20259917384953202, volume: 0.5167482122694768,
  height: 0.5130515130515131}
- {id: 1, label: ARM_B, length: 0.1891908651195683, volume: 0.11733157696650356, height: 0.8319088319088317}
- {id: 2, label: BODY, length: 0.027328731133512207, volume: 0.03076778321415129,
  height: 0.7811965811965811}
- {id: 3, label: LEG_B, length: 0.12552556953941651, volume: 0.07150922092585622,
  height: 0.1538461538461538}
- {id: 4, label: LEG_A, length: 0.14596987131857395, volume: 0.07075649228453142,
  height: 0.126232741617357}
- {id: 5, label: HEAD, length: 0.09712734546651298, volume: 0.11629657508468194, height: 0.9087481146304675}
- {id: 6, label: ARM_A, length: 0.2122584435728841, volume: 0.07659013925479863, height: 0.7605580693815988}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
