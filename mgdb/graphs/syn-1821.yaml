id: syn-1821
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16365676129866927, volume: 0.10471204188481675,
  height: 0.7434245840042942}
- {id: 1, label: BODY, length: 0.08847898745378657, volume: 0.193146120894812, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.08534563290773316, volume: 0.1179438362684436, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.25395345624325655, volume: 0.2545454545454546, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.16792385653221578, volume: 0.10452165635411709,
  height: 0.7428878153515835}
- {id: 5, label: LEG_A, length: 0.24064130556433871, volume: 0.225130890052356, height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
