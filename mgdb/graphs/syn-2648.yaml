id: syn-2648
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.26114260655718663, volume: 0.252041254834551, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.15909589917839395, volume: 0.09980661796304255,
  height: 0.7707231040564375}
- {id: 2, label: BODY, length: 0.07817109936272186, volume: 0.18231628706489045, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.07451690700203158, volume: 0.1096905887408681, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.267977588721272, volume: 0.2581650193382037, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.15909589917839398, volume: 0.09798023205844436,
  height: 0.7707231040564375}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
