id: syn-3114
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: LEG_A, length: 0.27030784600178753, volume: 0.1881589618815896, height: 0.727214377406932}
- {id: 1, label: BODY, length: 0.09554313417630893, volume: 0.14458453144584532, height: 0.6829268292682927}
- {id: 2, label: HEAD, length: 0.09883500806842867, volume: 0.1111848411118484, height: 0.9017216642754663}
- {id: 3, label: BODY_LEGS, length: 0.2675088346904034, volume: 0.3788984737889847,
  height: 0.2692882030861125}
- {id: 4, label: ARM_A, length: 0.2678051770630715, volume: 0.17717319177173188, height: 0.7251407129455909}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
