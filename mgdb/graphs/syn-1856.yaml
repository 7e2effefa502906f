id: syn-1856
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1900733302795816, volume: 0.10336356764928194, height: 0.7367965367965368}
- {id: 1, label: LOWBODY, length: 0.06037342900579665, volume: 0.1044973544973545,
  height: 0.6688311688311689}
- {id: 2, label: BODY, length: 0.023946436546175454, volume: 0.024281934996220715,
  height: 0.7662337662337662}
- {id: 3, label: LEG_B, length: 0.29540094345662404, volume: 0.2881708238851096, height: 0.2707292707292707}
- {id: 4, label: HEAD_UPARM, length: 0.08942148956945571, volume: 0.1637377173091459,
  height: 0.8961038961038961}
- {id: 5, label: LEG_A, length: 0.24670971282277027, volume: 0.23185941043083902,
  height: 0.45273331319842947}
- {id: 6, label: ARM_A, length: 0.09407465831959624, volume: 0.08408919123204837,
  height: 0.7186147186147186}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
