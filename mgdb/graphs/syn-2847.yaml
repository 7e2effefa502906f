id: syn-2847
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+knee_raised_r+kick_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: knee_raised_r
  left_arm_pose: kick_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1676666417865876, volume: 0.09332034210241422, height: 0.8538908246225317}
- {id: 1, label: LEG_B, length: 0.22692717940543453, volume: 0.24813251055537514,
  height: 0.4585711814564952}
- {id: 2, label: LOWBODY, length: 0.07368016234788734, volume: 0.18750676626610374,
  height: 0.6890243902439025}
- {id: 3, label: BODY, length: 0.013960072547615093, volume: 0.010609505250622497,
  height: 0.8035230352303523}
- {id: 4, label: HEAD, length: 0.0704162405383792, volume: 0.10945112049366679, height: 0.9085365853658537}
- {id: 5, label: LEG_A, length: 0.2565157878491138, volume: 0.2593915773519542, height: 0.2706703482129161}
- {id: 6, label: ARM_A, length: 0.1908339155249824, volume: 0.09158817797986361, height: 0.8061288305190745}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
