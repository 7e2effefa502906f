id: syn-2766
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+kick_r+rest+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: kick_r
  left_arm_pose: rest
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1785053715455819, volume: 0.09047669379558186, height: 0.6908875338753389}
- {id: 1, label: BODY, length: 0.08003730602999845, volume: 0.193848430398478, height: 0.6893631436314364}
- {id: 2, label: HEAD, length: 0.07899410472117314, volume: 0.11151041116161084, height: 0.9020803443328551}
- {id: 3, label: LEG_B, length: 0.23280855238489503, volume: 0.25166472888700986,
  height: 0.4124661246612466}
- {id: 4, label: ARM_A, length: 0.18145114559137782, volume: 0.10707113412958463,
  height: 0.7551736881005174}
- {id: 5, label: LEG_A, length: 0.24820351972697366, volume: 0.24542860162773492,
  height: 0.27059364933271973}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
