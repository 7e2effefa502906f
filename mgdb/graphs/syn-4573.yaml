id: syn-4573
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1275
nodes:
- {id: 0, label: LEG_A, length: 0.22544961481106116, volume: 0.23185856275837807,
  height: 0.2746478873239437}
- {id: 1, label: LOWBODY, length: 0.07052115830778392, volume: 0.18752748702612368,
  height: 0.647887323943662}
- {id: 2, label: LEG_B, length: 0.22502415623347044, volume: 0.22851614038173984,
  height: 0.275}
- {id: 3, label: ARM_A, length: 0.16818713082611877, volume: 0.11126748174861467,
  height: 0.7616066770996347}
- {id: 4, label: HEAD, length: 0.09217086667692527, volume: 0.12991468027091213, height: 0.8940727699530516}
- {id: 5, label: BODY, length: 0.013889357912457682, volume: 0.02058228516140382,
  height: 0.7636932707355244}
- {id: 6, label: ARM_B, length: 0.1591005448159668, volume: 0.08866215146450876, height: 0.7541784037558685}
- {id: 7, label: UNLABELED, length: 0.025950147165855086, volume: 0.0014073357375318852,
  height: 0.6450704225352112}
- {id: 8, label: UNLABELED, length: 0.019707023250360983, volume: 0.00026387545078722846,
  height: 0.630281690140845}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
