id: syn-0198
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.1876555568751839, volume: 0.13004816598740274, height: 0.9068627450980394}
- {id: 1, label: LEG_B, length: 0.2361687162270041, volume: 0.24438680992960357, height: 0.26104328523862375}
- {id: 2, label: BODY, length: 0.08069277984428623, volume: 0.18873656909966655, height: 0.6594427244582044}
- {id: 3, label: HEAD, length: 0.0716586739513377, volume: 0.07743608743979252, height: 0.8757352941176471}
- {id: 4, label: LEG_A, length: 0.23616871622700414, volume: 0.23482771396813634,
  height: 0.2608213096559378}
- {id: 5, label: ARM_A, length: 0.18765555687518393, volume: 0.1245646535753983, height: 0.9068627450980394}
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
