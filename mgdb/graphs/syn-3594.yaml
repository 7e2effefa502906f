id: syn-3594
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17751583839525148, volume: 0.11197822141560798,
  height: 0.78714859437751}
- {id: 1, label: BODY, length: 0.07407211659020119, volume: 0.13617664851784633, height: 0.6755020080321286}
- {id: 2, label: LEG_A, length: 0.26437517539333466, volume: 0.273502722323049, height: 0.2784723800863832}
- {id: 3, label: HEAD, length: 0.0938687429207091, volume: 0.14083484573502722, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.1719389538771475, volume: 0.1235934664246824, height: 0.6758647493198601}
- {id: 5, label: LEG_A, length: 0.07506394667908226, volume: 0.12837265577737444,
  height: 0.5638554216867471}
- {id: 6, label: LEG_B, length: 0.14316522614427374, volume: 0.08554143980641259,
  height: 0.40490533562822717}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
