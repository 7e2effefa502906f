id: syn-2000
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_A, length: 0.2280989081480772, volume: 0.25184068127384013, height: 0.247438524590164}
- {id: 1, label: ARM_B, length: 0.10398535477021473, volume: 0.09145746473875632,
  height: 0.6333045729076792}
- {id: 2, label: LOWBODY, length: 0.09301550748343196, volume: 0.07957065554865608,
  height: 0.48487509758001557}
- {id: 3, label: BODY, length: 0.05599554703803738, volume: 0.08028031579881131, height: 0.5966530054644809}
- {id: 4, label: UNLABELED, length: 0.012084457109195933, volume: 0.00576598953251131,
  height: 0.7049180327868853}
- {id: 5, label: HEAD_UPARM, length: 0.08856006326686337, volume: 0.15541559478399716,
  height: 0.8606557377049181}
- {id: 6, label: LEG_A, length: 0.04966757296945302, volume: 0.10831189567994323,
  height: 0.4407445355191256}
- {id: 7, label: ARM_A, length: 0.19213365014633713, volume: 0.10316685886631775,
  height: 0.7390710382513661}
- {id: 8, label: LEG_B, length: 0.17645893906838925, volume: 0.12419054377716668,
  height: 0.20170363227258115}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
