id: syn-3899
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1740
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16500847637174904, volume: 0.44985171205176594,
  height: 0.5470742685671418}
- {id: 1, label: HEAD, length: 0.0865597172549625, volume: 0.11256403343219196, height: 0.8419331395348838}
- {id: 2, label: ARM_A, length: 0.18205732905162916, volume: 0.09733081693178754,
  height: 0.8556201550387597}
- {id: 3, label: ARM_B, length: 0.18256450137808572, volume: 0.09827446751145862,
  height: 0.865477145148356}
- {id: 4, label: LEG_B, length: 0.18740706523063344, volume: 0.12173092477756807,
  height: 0.17183462532299737}
- {id: 5, label: LEG_A, length: 0.19640291071294003, volume: 0.12024804529522781,
  height: 0.18673050615595074}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [4, 5]
