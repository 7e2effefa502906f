# Pose library of the synthetic body (paper Fig. 5 / Table 1 topologies).
# pose name -> topology (synth.poses.TOPOLOGIES), description, bones: {bone: [x, y, z]}
# Euler XYZ degrees in each bone's rest frame (synth.skinning.pose_body), optional
# touch / apart: part pairs whose skin must be < 1 cm / > 4 cm apart (tests/synth/test_poses.py).
# Angles were tuned by pointing bones along chosen world directions
# (synth.retarget.rotations_from_directions) and checking the contacts.
t_pose:
  topology: free
  description: 'T pose: arms horizontal, legs slightly apart'
  bones:
    LeftArm: [3.8, -1.8, 50.1]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [3.8, 1.8, -50.1]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
  - [upper_arm_l, torso]
  - [upper_arm_r, torso]
  - [upper_leg_l, upper_leg_r]
  - [head, upper_arm_l]
a_pose:
  topology: free
  description: 'A pose: straight arms 45 degrees down'
  bones:
    LeftArm: [0.8, -0.0, 5.3]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
rest:
  topology: free
  description: MakeHuman rest pose (arms down and out, elbows bent forward)
  bones: {}
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
arms_raised:
  topology: free
  description: both arms raised above the head in a V
  bones:
    LeftArm: [4.0, -6.6, 118.2]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [4.0, 6.6, -118.2]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
  - [hand_l, hand_r]
  - [arm_l, head]
arms_forward:
  topology: free
  description: both arms straight forward, horizontal
  bones:
    LeftArm: [84.9, -1.7, 1.9]
    LeftForeArm: [-43.2, -4.5, -11.5]
    RightArm: [84.9, 1.7, -1.9]
    RightForeArm: [-43.2, 4.5, 11.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
  - [hand_l, hand_r]
arm_raised_l:
  topology: free
  description: left arm raised up, right arm in A
  bones:
    LeftArm: [3.7, -6.9, 123.3]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
wave_r:
  topology: free
  description: right hand waving above the shoulder, left arm in A
  bones:
    LeftArm: [0.8, -0.0, 5.3]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [4.1, 2.2, -55.8]
    RightForeArm: [-11.0, -6.7, -62.4]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
  - [arm_r, head]
walk_l:
  topology: free
  description: walking, left leg forward, arms swinging
  bones:
    LeftUpLeg: [-21.4, 0.0, 0.3]
    RightUpLeg: [21.9, 0.2, -1.2]
    LeftLeg: [10.6, -0.3, 3.5]
    RightLeg: [3.8, 0.1, -3.0]
    LeftArm: [-24.3, -3.6, -16.8]
    LeftForeArm: [-33.1, -3.0, -10.1]
    RightArm: [21.7, -4.0, 20.6]
    RightForeArm: [-31.7, 2.3, 8.1]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
walk_r:
  topology: free
  description: walking, right leg forward, arms swinging
  bones:
    LeftUpLeg: [21.9, -0.2, 1.2]
    RightUpLeg: [-21.4, -0.0, -0.3]
    LeftLeg: [3.8, -0.1, 3.0]
    RightLeg: [10.6, 0.3, -3.5]
    LeftArm: [21.7, 4.0, -20.6]
    LeftForeArm: [-31.7, -2.3, -8.1]
    RightArm: [-24.3, 3.6, 16.8]
    RightForeArm: [-33.1, 3.0, 10.1]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
knee_raised_l:
  topology: free
  description: left knee raised to hip height, arms in A
  bones:
    LeftUpLeg: [-85.9, -6.5, -7.0]
    RightUpLeg: [2.7, 0.0, -0.9]
    LeftLeg: [79.8, -11.2, 13.4]
    RightLeg: [-8.1, -0.6, -7.9]
    LeftArm: [1.3, -0.1, 11.6]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [1.3, 0.1, -11.6]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
knee_raised_r:
  topology: free
  description: right knee raised to hip height, arms forward
  bones:
    LeftUpLeg: [2.7, -0.0, 0.9]
    RightUpLeg: [-85.9, 6.5, 7.0]
    LeftLeg: [-8.1, 0.6, 7.9]
    RightLeg: [79.8, 11.2, -13.4]
    LeftArm: [74.5, 2.3, -3.1]
    LeftForeArm: [-36.0, -1.3, -3.9]
    RightArm: [74.5, -2.3, 3.1]
    RightForeArm: [-36.0, 1.3, 3.9]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
squat:
  topology: free
  description: squat with thighs near horizontal, arms forward
  bones:
    LeftUpLeg: [-64.7, -11.6, -18.1]
    LowerBack: [20.0, 0.0, 0.0]
    RightUpLeg: [-64.7, 11.6, 18.1]
    LeftLeg: [84.9, -13.5, 14.7]
    RightLeg: [84.9, 13.5, -14.7]
    LeftArm: [89.4, -19.9, 20.1]
    LeftFoot: [-26.1, 3.9, 16.9]
    LeftForeArm: [-42.8, -4.1, -10.5]
    RightArm: [89.4, 19.9, -20.1]
    RightFoot: [-26.1, -3.9, -16.9]
    RightForeArm: [-42.8, 4.1, 10.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, leg_l]
  - [forearm_r, leg_r]
kick_r:
  topology: free
  description: right leg kicking forward, arms out
  bones:
    LeftUpLeg: [2.7, -0.0, 0.9]
    RightUpLeg: [-55.9, 1.4, 2.6]
    LeftLeg: [-8.1, 0.6, 7.9]
    RightLeg: [-7.8, -0.2, -2.2]
    LeftArm: [2.9, -0.9, 33.5]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [2.9, 0.9, -33.5]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
lunge_l:
  topology: free
  description: forward lunge on the left leg, hands reaching forward
  bones:
    LeftUpLeg: [-55.9, -1.4, -2.6]
    RightUpLeg: [37.5, 0.5, -1.5]
    LeftLeg: [55.9, -5.2, 9.8]
    RightLeg: [15.1, 0.1, -0.6]
    LeftArm: [84.4, -14.1, 15.5]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [84.4, 14.1, -15.5]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
reach_side_l:
  topology: free
  description: leaning to the right reaching up-left
  bones:
    LowerBack: [0.0, 0.0, 10.0]
    Spine: [0.0, 0.0, 8.0]
    LeftArm: [4.6, -4.7, 91.4]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [2.4, 0.5, -22.8]
    RightForeArm: [-45.5, 4.0, 9.5]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
arm_on_body_l:
  topology: arm_on_body
  description: left arm hanging straight against the side, right arm in A
  bones:
    LeftArm: [-2.7, -1.0, -39.5]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [upper_arm_l, torso]
  - [lower_arm_l, torso]
  apart:
  - [forearm_r, torso]
  - [shin_l, shin_r]
arm_on_body_r:
  topology: arm_on_body
  description: right arm hanging straight against the side, left arm in T
  bones:
    LeftArm: [3.8, -1.8, 50.1]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [-2.7, 1.0, 39.5]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [upper_arm_r, torso]
  - [lower_arm_r, torso]
  apart:
  - [forearm_l, torso]
  - [shin_l, shin_r]
arms_on_body:
  topology: arms_on_body
  description: both arms hanging straight against the sides
  bones:
    LeftArm: [-2.7, -1.0, -39.5]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [-2.7, 1.0, 39.5]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [upper_arm_l, torso]
  - [lower_arm_l, torso]
  - [upper_arm_r, torso]
  - [lower_arm_r, torso]
  apart:
  - [shin_l, shin_r]
upper_arm_on_body_l:
  topology: upper_arm_on_body
  description: left upper arm against the side, forearm forward; right arm in A
  bones:
    LeftArm: [-2.7, -1.0, -39.5]
    LeftForeArm: [42.6, -2.3, 5.9]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [upper_arm_l, torso]
  apart:
  - [hand_l, torso]
  - [forearm_r, torso]
  - [shin_l, shin_r]
upper_arms_on_body:
  topology: upper_arm_on_body
  description: both upper arms against the sides, forearms forward
  bones:
    LeftArm: [-2.7, -1.0, -39.5]
    LeftForeArm: [42.6, -2.3, 5.9]
    RightArm: [-2.7, 1.0, 39.5]
    RightForeArm: [42.6, 2.3, -5.9]
  touch:
  - [upper_arm_l, torso]
  - [upper_arm_r, torso]
  apart:
  - [hand_l, torso]
  - [hand_r, torso]
  - [shin_l, shin_r]
hand_on_belly_l:
  topology: forearm_on_body
  description: left forearm across the belly, right arm in A
  bones:
    LeftArm: [11.8, 3.3, -31.4]
    LeftForeArm: [31.8, 24.0, -73.4]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [lower_arm_l, torso]
  - [hand_l, torso]
  apart:
  - [forearm_r, torso]
  - [shin_l, shin_r]
hands_clasped:
  topology: hands_clasped
  description: hands clasped in front of the belly, arms clear of the body
  bones:
    LeftArm: [49.4, 5.6, -12.0]
    LeftForeArm: [24.5, 5.7, -26.0]
    RightArm: [49.4, -5.6, 12.0]
    RightForeArm: [24.5, -5.7, 26.0]
  touch:
  - [hand_l, hand_r]
  apart:
  - [lower_arm_l, torso]
  - [lower_arm_r, torso]
  - [shin_l, shin_r]
hands_on_head:
  topology: hands_on_head
  description: both hands on top of the head, elbows out
  bones:
    LeftArm: [4.7, -4.3, 85.0]
    LeftForeArm: [5.8, -6.4, 95.9]
    LeftHand: [67.7, 12.8, -18.9]
    RightArm: [4.7, 4.3, -85.0]
    RightForeArm: [5.8, 6.4, -95.9]
    RightHand: [67.7, -12.8, 18.9]
  touch:
  - [hand_l, head]
  - [hand_r, head]
  apart:
  - [lower_arm_l, torso]
  - [lower_arm_r, torso]
  - [shin_l, shin_r]
hands_on_hips:
  topology: hands_on_hips
  description: hands on the hips, elbows out (akimbo)
  bones:
    LeftArm: [-4.3, 0.5, 13.8]
    LeftForeArm: [3.8, 4.2, -95.6]
    RightArm: [-4.3, -0.5, -13.8]
    RightForeArm: [3.8, -4.2, 95.6]
  touch:
  - [hand_l, torso]
  - [hand_r, torso]
  apart:
  - [shin_l, shin_r]
arms_crossed:
  topology: arms_crossed
  description: arms folded across the chest
  bones:
    LeftArm: [24.3, 6.1, -27.6]
    LeftForeArm: [53.1, 31.1, -58.2]
    RightArm: [28.7, -7.0, 26.9]
    RightForeArm: [57.2, -28.3, 49.6]
  touch:
  - [lower_arm_l, lower_arm_r]
  - [forearm_l, torso]
  apart:
  - [shin_l, shin_r]
legs_together:
  topology: legs_together
  description: legs pressed together, arms in T
  bones:
    LeftUpLeg: [2.2, -0.3, 15.4]
    RightUpLeg: [2.2, 0.3, -15.4]
    LeftLeg: [-7.2, -0.3, -5.4]
    RightLeg: [-7.2, 0.3, 5.4]
    LeftArm: [3.8, -1.8, 50.1]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [3.8, 1.8, -50.1]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [lower_leg_l, lower_leg_r]
  - [upper_leg_l, upper_leg_r]
  apart:
  - [forearm_l, torso]
  - [forearm_r, torso]
legs_together_a:
  topology: legs_together
  description: legs pressed together, arms in A
  bones:
    LeftUpLeg: [2.2, -0.3, 15.4]
    RightUpLeg: [2.2, 0.3, -15.4]
    LeftLeg: [-7.2, -0.3, -5.4]
    RightLeg: [-7.2, 0.3, 5.4]
    LeftArm: [0.8, -0.0, 5.3]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [0.8, 0.0, -5.3]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [lower_leg_l, lower_leg_r]
  - [upper_leg_l, upper_leg_r]
  apart:
  - [forearm_l, torso]
  - [forearm_r, torso]
head_on_shoulder_l:
  topology: head_on_shoulder
  description: head tilted onto the raised left shoulder, arms out
  bones:
    LeftShoulder: [0.0, 0.0, 20.0]
    Neck: [0.0, 0.0, -30.0]
    Neck1: [0.0, 0.0, -25.0]
    Head: [0.0, 0.0, -20.0]
    LeftArm: [-0.1, 0.0, 58.2]
    LeftForeArm: [-36.4, -10.3, -30.6]
    RightArm: [2.2, 0.5, -23.7]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [head, upper_arm_l]
  apart:
  - [shin_l, shin_r]
  - [forearm_l, torso]
  - [forearm_r, torso]
full:
  topology: full
  description: 'arms against the sides and legs together: one branch'
  bones:
    LeftUpLeg: [2.2, -0.3, 15.4]
    RightUpLeg: [2.2, 0.3, -15.4]
    LeftLeg: [-7.2, -0.3, -5.4]
    RightLeg: [-7.2, 0.3, 5.4]
    LeftArm: [-2.7, -1.0, -39.5]
    LeftForeArm: [-45.5, -4.0, -9.5]
    RightArm: [-2.7, 1.0, 39.5]
    RightForeArm: [-45.5, 4.0, 9.5]
  touch:
  - [upper_arm_l, torso]
  - [lower_arm_l, torso]
  - [upper_arm_r, torso]
  - [lower_arm_r, torso]
  - [lower_leg_l, lower_leg_r]
  - [upper_leg_l, upper_leg_r]
