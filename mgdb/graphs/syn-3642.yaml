id: syn-3642
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_r+kick_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_r
  left_arm_pose: kick_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02900794266088555, volume: 0.0025505556567680817,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.15633295209082035, volume: 0.10317604906783263,
  height: 0.8566100823045268}
- {id: 2, label: UNLABELED, length: 0.01936832791396214, volume: 0.0010323677658346997,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2225606210764118, volume: 0.24163478472095706, height: 0.2505446623093681}
- {id: 4, label: BODY, length: 0.06980688821517682, volume: 0.17532033764498695, height: 0.655047204066812}
- {id: 5, label: HEAD, length: 0.08497514036077942, volume: 0.12400558693143864, height: 0.8882391163092918}
- {id: 6, label: LEG_A, length: 0.20411799937975025, volume: 0.2401165968300237, height: 0.27858293075684387}
- {id: 7, label: ARM_A, length: 0.17626612167352346, volume: 0.11003825833485152,
  height: 0.792459125792459}
- {id: 8, label: UNLABELED, length: 0.017554621663338432, volume: 0.0007287301876480233,
  height: 0.7191358024691358}
- {id: 9, label: UNLABELED, length: 0.020009384965351876, volume: 0.0013967328596587113,
  height: 0.7111111111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
