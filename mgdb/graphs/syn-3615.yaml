id: syn-3615
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17686360492906233, volume: 0.11097395383286013,
  height: 0.78714859437751}
- {id: 1, label: LEG_B, length: 0.25928274839822024, volume: 0.27533637822491047,
  height: 0.2725517454433117}
- {id: 2, label: BODY, length: 0.07198115785920166, volume: 0.14979632144179728, height: 0.6749665327978581}
- {id: 3, label: HEAD, length: 0.09313134272603432, volume: 0.13473645228984074, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.18650647536098655, volume: 0.09875324034069867,
  height: 0.8175053153791636}
- {id: 5, label: LEG_A, length: 0.21223467072649488, volume: 0.2304036538698926, height: 0.4576400841461082}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
