id: syn-1626
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.2192360605793373, volume: 0.0963441995512736, height: 0.8451656524678836}
- {id: 1, label: LEG_B, length: 0.30358586875231824, volume: 0.24336808763362813,
  height: 0.22189614412651823}
- {id: 2, label: BODY_ARM, length: 0.10592552072067403, volume: 0.26976375874356606,
  height: 0.5800340570455513}
- {id: 3, label: HEAD_UPARM, length: 0.09527506610659248, volume: 0.16893229510360305,
  height: 0.7643678160919539}
- {id: 4, label: LEG_A, length: 0.27597748384107795, volume: 0.2215916589679293, height: 0.23505301612759505}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
