id: syn-2844
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2541915830895743, volume: 0.2256851155292853,
  height: 0.8992682926829269}
- {id: 1, label: BODY, length: 0.08047368388385986, volume: 0.19312197743148843, height: 0.671449067431851}
- {id: 2, label: LEG_B, length: 0.23339074719884298, volume: 0.260612573885008, height: 0.4116531165311653}
- {id: 3, label: ARM_A, length: 0.18547561694747636, volume: 0.09091886082751209,
  height: 0.8304878048780487}
- {id: 4, label: LEG_A, length: 0.24646836888024662, volume: 0.22966147232670606,
  height: 0.26454033771106944}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
