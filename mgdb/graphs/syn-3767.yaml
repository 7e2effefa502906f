id: syn-3767
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.14798219747531138, volume: 0.09647617790682327,
  height: 0.7162764771460425}
- {id: 1, label: LEG_B, length: 0.2636458187853823, volume: 0.2672561699881219, height: 0.2851291745431631}
- {id: 2, label: HEAD, length: 0.09423292044643942, volume: 0.14438432097136067, height: 0.8975845410628019}
- {id: 3, label: BODY, length: 0.07383943489259609, volume: 0.14517619110465882, height: 0.6896135265700485}
- {id: 4, label: LEG_A, length: 0.27482530259615917, volume: 0.24864722185561564,
  height: 0.2844990548204158}
- {id: 5, label: ARM_A, length: 0.14547432580411188, volume: 0.09805991817341955,
  height: 0.7252415458937198}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
