id: syn-3728
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.025177880946082525, volume: 0.002495098912849759,
  height: 0.5662650602409639}
- {id: 1, label: ARM_B, length: 0.12992318755843665, volume: 0.11031901621814293,
  height: 0.7007159071066875}
- {id: 2, label: UNLABELED, length: 0.015318433390165226, volume: 0.0005346640527535199,
  height: 0.5903614457831325}
- {id: 3, label: LEG_B, length: 0.22073960224723815, volume: 0.2151131705578328, height: 0.389558232931727}
- {id: 4, label: BODY, length: 0.06949065702852167, volume: 0.13527000534664052, height: 0.6634538152610441}
- {id: 5, label: LOWBODY, length: 0.01951928133094248, volume: 0.029822372720251882,
  height: 0.5582329317269077}
- {id: 6, label: HEAD, length: 0.08997518192128155, volume: 0.13841858254618902, height: 0.890720777848235}
- {id: 7, label: ARM_A, length: 0.19956226182670256, volume: 0.16645874175726252,
  height: 0.7251864601262192}
- {id: 8, label: LEG_A, length: 0.23029351375062912, volume: 0.20156834788807698,
  height: 0.2544873371035161}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [5, 8]
- [6, 7]
- [7, 8]
