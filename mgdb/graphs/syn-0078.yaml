id: syn-0078
topology: ARM+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.13766486583834056, volume: 0.08240839288429375,
  height: 0.6283783783783784}
- {id: 1, label: LOWARM_A, length: 0.050695175393917075, volume: 0.0938117682834119,
  height: 0.6351351351351352}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.17560382205693445, volume: 0.3486391972023719,
  height: 0.8445945945945946}
- {id: 3, label: LEG_B, length: 0.31521959952398143, volume: 0.23597384825908468,
  height: 0.28438438438438424}
- {id: 4, label: LEG_A, length: 0.3208165371868265, volume: 0.23916679337083774, height: 0.29207616707616696}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
