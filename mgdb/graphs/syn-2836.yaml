id: syn-2836
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.14763024763273658, volume: 0.09392789373814042,
  height: 0.7250109122653863}
- {id: 1, label: BODY, length: 0.013219127641259418, volume: 0.010647269660552393,
  height: 0.8087201125175809}
- {id: 2, label: HEAD, length: 0.07395066288868216, volume: 0.11026776301918619, height: 0.9113924050632911}
- {id: 3, label: LEG_B, length: 0.238976634915784, volume: 0.2513177313936327, height: 0.42750287686996535}
- {id: 4, label: LOWBODY, length: 0.06738345046529834, volume: 0.17288635884461312,
  height: 0.7031344183242917}
- {id: 5, label: LEG_A, length: 0.2669201736227901, volume: 0.26934429685852834, height: 0.28715424285044533}
- {id: 6, label: ARM_A, length: 0.1919197028334494, volume: 0.09160868648534684, height: 0.861603375527426}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
