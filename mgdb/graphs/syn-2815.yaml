id: syn-2815
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18449029128975555, volume: 0.09917003617791019,
  height: 0.8185871056241425}
- {id: 1, label: LEG_B, length: 0.2444983030499942, volume: 0.2532453713556076, height: 0.29629629629629634}
- {id: 2, label: BODY, length: 0.08051677892924272, volume: 0.18823153862523942, height: 0.6920842411038491}
- {id: 3, label: HEAD, length: 0.07618269313245372, volume: 0.11459885081932326, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.2502778626939897, volume: 0.24452011066184295, height: 0.2815764482431149}
- {id: 5, label: ARM_A, length: 0.16403407090456412, volume: 0.1002340923600766, height: 0.7213991769547324}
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
