id: syn-2548
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18254831654998263, volume: 0.09781307801109781,
  height: 0.8602316602316601}
- {id: 1, label: LEG_B, length: 0.2500317687912074, volume: 0.24654553367424653, height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07411245206653767, volume: 0.1865955826351866, height: 0.6427364864864864}
- {id: 3, label: HEAD, length: 0.08491560166777021, volume: 0.11826787074311826, height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.22986122099297118, volume: 0.2567729300402568, height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.17853063993153093, volume: 0.09400500489609401,
  height: 0.8585055643879171}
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
