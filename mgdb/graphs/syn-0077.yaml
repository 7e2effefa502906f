id: syn-0077
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2339995926266764, volume: 0.18551774076755972, height: 0.2686799501867994}
- {id: 1, label: ARM_B, length: 0.17534538115985907, volume: 0.13251267197682837,
  height: 0.6885529837820813}
- {id: 2, label: LOWBODY, length: 0.026819928786548736, volume: 0.028530050687907316,
  height: 0.5771689497716895}
- {id: 3, label: LOWBODY, length: 0.0924650120971796, volume: 0.18088341781317885,
  height: 0.6989345509893455}
- {id: 4, label: BODY, length: 0.015152893687269374, volume: 0.013758146270818247,
  height: 0.8203957382039574}
- {id: 5, label: HEAD, length: 0.07114999352151469, volume: 0.10282404055032585, height: 0.9178082191780821}
- {id: 6, label: LEG_A, length: 0.25563809004676075, volume: 0.22056480811006515,
  height: 0.2887874175545407}
- {id: 7, label: ARM_A, length: 0.12942910807419142, volume: 0.13540912382331644,
  height: 0.7232006958034354}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
