id: syn-1844
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19889004743254254, volume: 0.11764163129728733,
  height: 0.48408521303258145}
- {id: 1, label: HEAD, length: 0.07276013609203823, volume: 0.10896844436242849, height: 0.6970310391363024}
- {id: 2, label: LOWBODY, length: 0.057384463163850166, volume: 0.13867872301162576,
  height: 0.4612010796221322}
- {id: 3, label: LEG_B, length: 0.22149302916456523, volume: 0.2523528326259457, height: 0.19835526315789476}
- {id: 4, label: BODY, length: 0.027952641505701002, volume: 0.041981915482561354,
  height: 0.5798245614035088}
- {id: 5, label: LEG_A, length: 0.22935633751174514, volume: 0.2716368333640893, height: 0.20165238678090577}
- {id: 6, label: ARM_A, length: 0.16547124677265782, volume: 0.06800147628713785,
  height: 0.8024803387779796}
- {id: 7, label: UNLABELED, length: 0.02669209835689995, volume: 0.0007381435689241557,
  height: 0.9921052631578948}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [6, 7]
