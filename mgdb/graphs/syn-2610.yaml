id: syn-2610
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.09588313557464564, volume: 0.01568421052631579,
  height: 0.5670731707317074}
- {id: 1, label: ARM_A, length: 0.10284916189235419, volume: 0.10926315789473684,
  height: 0.7567750677506776}
- {id: 2, label: BODY, length: 0.05664978232050627, volume: 0.05936842105263158, height: 0.6329268292682927}
- {id: 3, label: LEG_B, length: 0.2688469694214266, volume: 0.2248421052631579, height: 0.28707317073170735}
- {id: 4, label: LOWARM_A, length: 0.07471674293053356, volume: 0.15094736842105264,
  height: 0.6768292682926829}
- {id: 5, label: LEG_A, length: 0.2803599595616687, volume: 0.23094736842105262, height: 0.28311812529890007}
- {id: 6, label: HEAD_UPARMS_BODY, length: 0.12069424829886498, volume: 0.20894736842105263,
  height: 0.8841463414634146}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
