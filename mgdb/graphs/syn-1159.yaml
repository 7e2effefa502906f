id: syn-1159
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10011007547751548, volume: 0.0789223728520853,
  height: 0.6281094527363184}
- {id: 1, label: LOWBODY, length: 0.06929090425185984, volume: 0.036611691563768235,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.07186058441004346, volume: 0.05940765046196356,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.022372351147597454, volume: 0.011570676107417322,
  height: 0.7611940298507462}
- {id: 4, label: LEG_B, length: 0.23246494273838103, volume: 0.22346947586564198,
  height: 0.26738259919912627}
- {id: 5, label: LOWBODY, length: 0.0681523060077527, volume: 0.1083671530955876,
  height: 0.6497867803837952}
- {id: 6, label: HEAD, length: 0.07748461637939197, volume: 0.1462740695967533, height: 0.8871268656716417}
- {id: 7, label: LEG_A, length: 0.22063799868035172, volume: 0.22960020723598995,
  height: 0.2826720058245358}
- {id: 8, label: ARM_A, length: 0.13762622090710644, volume: 0.10577670322079266,
  height: 0.6489552238805969}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
