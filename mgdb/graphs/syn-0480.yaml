id: syn-0480
topology: ARM_C+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.17785071541568662, volume: 0.13501070663811562,
  height: 0.7293595679012347}
- {id: 1, label: BODY, length: 0.03209922183260685, volume: 0.035331905781584586,
  height: 0.7064814814814816}
- {id: 2, label: LEG_B, length: 0.2964441243336109, volume: 0.22612419700214131, height: 0.27962962962962956}
- {id: 3, label: LOWBODY, length: 0.0400212246748201, volume: 0.07259100642398288,
  height: 0.6256613756613758}
- {id: 4, label: HEAD_UPARM, length: 0.14009824792178305, volume: 0.3035331905781585,
  height: 0.8680555555555556}
- {id: 5, label: LEG_A, length: 0.31348646582149264, volume: 0.22740899357601715,
  height: 0.27962962962962956}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
