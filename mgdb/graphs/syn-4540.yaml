id: syn-4540
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 915
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.24829864847495614, volume: 0.4782102908277404,
  height: 0.8043478260869565}
- {id: 1, label: LEG_B, length: 0.36840591757110275, volume: 0.24447427293064874,
  height: 0.3206079886885825}
- {id: 2, label: LEG_A, length: 0.38329543395394106, volume: 0.2773154362416107, height: 0.30434782608695654}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
