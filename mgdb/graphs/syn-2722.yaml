id: syn-2722
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.1535195485529437, volume: 0.08809006517874778, height: 0.7152821813570069}
- {id: 1, label: LOWBODY, length: 0.05643970296894412, volume: 0.03802093620383173,
  height: 0.6238286479250337}
- {id: 2, label: BODY_LEGS, length: 0.41206306010066573, volume: 0.5437487655540194,
  height: 0.2974657249688409}
- {id: 3, label: BODY, length: 0.07826660334542744, volume: 0.05085917440252814, height: 0.6998904709748084}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.1461915364790751, volume: 0.18931463559154652,
  height: 0.8909321496512366}
- {id: 5, label: ARM_A, length: 0.1535195485529437, volume: 0.08996642306932649, height: 0.7152821813570069}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
