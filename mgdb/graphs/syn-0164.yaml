id: syn-0164
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1924123182064819, volume: 0.09827328927733957, height: 0.8064024390243903}
- {id: 1, label: BODY, length: 0.08102041242037675, volume: 0.19771903645278188, height: 0.6897018970189702}
- {id: 2, label: HEAD, length: 0.06854645393335362, volume: 0.10967810701342995, height: 0.9077743902439025}
- {id: 3, label: LEG_B, length: 0.2266964789664861, volume: 0.2515455126838627, height: 0.4124661246612466}
- {id: 4, label: LEG_A, length: 0.24446252629174509, volume: 0.24674909400980596,
  height: 0.27059364933271973}
- {id: 5, label: ARM_A, length: 0.1868618101815564, volume: 0.09603496056277977, height: 0.8060975609756097}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
