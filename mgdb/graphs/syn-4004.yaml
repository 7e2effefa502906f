id: syn-4004
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 390
nodes:
- {id: 0, label: BODY, length: 0.12057324276829626, volume: 0.31077459126239615, height: 0.6546092796092795}
- {id: 1, label: LEG_A, length: 0.23190735547512326, volume: 0.19619404985258646,
  height: 0.2399665551839464}
- {id: 2, label: ARM_A, length: 0.17987181681271522, volume: 0.1030554811042616, height: 0.7476790450928379}
- {id: 3, label: HEAD, length: 0.09242948414241817, volume: 0.11350844277673545, height: 0.9032451923076923}
- {id: 4, label: LEG_B, length: 0.18814594634805637, volume: 0.18118466898954705,
  height: 0.39188034188034193}
- {id: 5, label: ARM_B, length: 0.16293513184290698, volume: 0.09447869203966766,
  height: 0.8208004602235371}
- {id: 6, label: UNLABELED, length: 0.024137022610483817, volume: 0.0008040739748056821,
  height: 0.8835470085470084}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
- [5, 6]
