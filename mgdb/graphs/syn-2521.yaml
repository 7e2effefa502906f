id: syn-2521
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1386820127416164, volume: 0.10872001793319884, height: 0.6835609243697478}
- {id: 1, label: LEG_B, length: 0.20813195411254357, volume: 0.23485018306807143,
  height: 0.27260348583877997}
- {id: 2, label: LOWBODY, length: 0.07731058910362708, volume: 0.1606515728909811,
  height: 0.6185340802987863}
- {id: 3, label: HEAD, length: 0.08658351985051876, volume: 0.12949263991631174, height: 0.8746498599439778}
- {id: 4, label: UNLABELED, length: 0.013110417509936658, volume: 0.005379959650302623,
  height: 0.5016339869281047}
- {id: 5, label: LEG_A, length: 0.20558857187972543, volume: 0.1806769782559964, height: 0.24773755656108595}
- {id: 6, label: BODY, length: 0.08108070671711162, volume: 0.04677576029290892, height: 0.7127851140456182}
- {id: 7, label: ARM_A, length: 0.08218792823029926, volume: 0.06157064933124113,
  height: 0.785264105642257}
- {id: 8, label: LOWARM_A, length: 0.10732429985462127, volume: 0.07188223866098782,
  height: 0.611111111111111}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
