id: syn-0414
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.3012816983864467, volume: 0.23561090541905083, height: 0.2662553858206031}
- {id: 1, label: BODY_ARM, length: 0.09314933009975385, volume: 0.2245035341635813,
  height: 0.6818693693693695}
- {id: 2, label: HEAD_UPARM, length: 0.10273150651025695, volume: 0.18209357118815214,
  height: 0.891891891891892}
- {id: 3, label: LEG_A, length: 0.30961448360029076, volume: 0.250532929428924, height: 0.2720912401763464}
- {id: 4, label: ARM_A, length: 0.1932229814032518, volume: 0.10725905980029171, height: 0.8441722972972974}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
