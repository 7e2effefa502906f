id: syn-3723
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16287451554387736, volume: 0.11218429419881217,
  height: 0.737037037037037}
- {id: 1, label: LEG_B, length: 0.2232753753240423, volume: 0.239066530685704, height: 0.27858293075684387}
- {id: 2, label: BODY, length: 0.06900494363664589, volume: 0.14991901133841262, height: 0.6489197530864198}
- {id: 3, label: HEAD, length: 0.09704456297968773, volume: 0.1273621692962985, height: 0.8820987654320988}
- {id: 4, label: UNLABELED, length: 0.011114472799416603, volume: 0.007198992141100246,
  height: 0.5432098765432098}
- {id: 5, label: ARM_A, length: 0.20726253928781543, volume: 0.17151598776171334,
  height: 0.7130463797130463}
- {id: 6, label: LEG_A, length: 0.22942359042851462, volume: 0.19275301457795907,
  height: 0.23834719072814312}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
