id: syn-0657
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l+rest+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
  left_arm_pose: rest
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16404514853192326, volume: 0.0903715273903827, height: 0.810648148148148}
- {id: 1, label: BODY, length: 0.015499948972720622, volume: 0.01729331696976459,
  height: 0.7901234567901235}
- {id: 2, label: HEAD, length: 0.07892750575201023, volume: 0.11402432221354458, height: 0.9027777777777778}
- {id: 3, label: LEG_B, length: 0.25425341150056985, volume: 0.23753207631373427,
  height: 0.27789069557362245}
- {id: 4, label: LOWBODY, length: 0.07750429485974233, volume: 0.20216445386589313,
  height: 0.6666666666666669}
- {id: 5, label: ARM_A, length: 0.1541387906227154, volume: 0.10532187883521144, height: 0.7667069243156198}
- {id: 6, label: LEG_A, length: 0.25563089976031816, volume: 0.2332924244114694, height: 0.260837542087542}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
