id: syn-4190
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 360
nodes:
- {id: 0, label: ARM_A, length: 0.18466131073510378, volume: 0.10838554859352086,
  height: 0.7098765432098766}
- {id: 1, label: HEAD, length: 0.06627004399262797, volume: 0.10305292627649647, height: 0.8323045267489713}
- {id: 2, label: ARM_B, length: 0.2000637735509998, volume: 0.10011998400213305, height: 0.8750467639356528}
- {id: 3, label: BODY, length: 0.10015255240396569, volume: 0.22650313291561122, height: 0.6486625514403292}
- {id: 4, label: LEG_A, length: 0.2288203688334087, volume: 0.23570190641247832, height: 0.27178783721993605}
- {id: 5, label: LEG_B, length: 0.22003195048389393, volume: 0.22623650179976004,
  height: 0.6975896531452086}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
