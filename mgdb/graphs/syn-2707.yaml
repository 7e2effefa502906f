id: syn-2707
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: BODY, length: 0.06445694392292182, volume: 0.04961948249619482, height: 0.5201822916666667}
- {id: 1, label: LEG_B, length: 0.26978844233853433, volume: 0.2580416032470827, height: 0.24575407608695646}
- {id: 2, label: BODY_ARM, length: 0.07315736912871272, volume: 0.17463216641298832,
  height: 0.6088541666666666}
- {id: 3, label: HEAD_UPARM, length: 0.09853871121414465, volume: 0.1752409944190766,
  height: 0.859375}
- {id: 4, label: LEG_A, length: 0.27994181519589706, volume: 0.2424150177574835, height: 0.24541440217391297}
- {id: 5, label: ARM_A, length: 0.21411671819978959, volume: 0.10005073566717401,
  height: 0.8088942307692307}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
