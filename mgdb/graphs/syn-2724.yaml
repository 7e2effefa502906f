id: syn-2724
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.1951678596918791, volume: 0.11012509355287073, height: 0.734877734877735}
- {id: 1, label: LEG_B, length: 0.31375609014158545, volume: 0.2432374639153213, height: 0.2652761457109283}
- {id: 2, label: BODY_ARM, length: 0.09279854557027238, volume: 0.19384154816636373,
  height: 0.6424549549549549}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10983272686823502, volume: 0.20207420079118998,
  height: 0.8781412991939308}
- {id: 4, label: LEG_A, length: 0.28844477772802807, volume: 0.2507216935742542, height: 0.28349626221966656}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
