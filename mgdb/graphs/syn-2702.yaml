id: syn-2702
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.20806633324293342, volume: 0.09606198917312386,
  height: 0.7522865853658538}
- {id: 1, label: LEG_B, length: 0.31591922060719435, volume: 0.25400700562572975,
  height: 0.2706703482129161}
- {id: 2, label: BODY_ARM, length: 0.10460347890311297, volume: 0.23988960832183417,
  height: 0.7007678410117435}
- {id: 3, label: HEAD_UPARM, length: 0.09310802285543485, volume: 0.15847574567455683,
  height: 0.9024390243902439}
- {id: 4, label: LEG_A, length: 0.27830294439132436, volume: 0.2515656512047553, height: 0.46095867208672087}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
