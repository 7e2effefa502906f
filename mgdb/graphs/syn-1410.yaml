id: syn-1410
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17320865143367703, volume: 0.10049379420792741,
  height: 0.6332263242375602}
- {id: 1, label: LEG_B, length: 0.2315807642988552, volume: 0.2266115040704658, height: 0.22977092587753672}
- {id: 2, label: BODY, length: 0.09056148881524251, volume: 0.22781262511677566, height: 0.5676238035788598}
- {id: 3, label: HEAD, length: 0.07024679882342827, volume: 0.11010276257840652, height: 0.7576243980738362}
- {id: 4, label: LEG_A, length: 0.25159105461519654, volume: 0.24089149873215004,
  height: 0.21690971392142794}
- {id: 5, label: ARM_A, length: 0.18281124201360047, volume: 0.09408781529427467,
  height: 0.8232890704800818}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
