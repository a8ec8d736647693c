# A fleet of 50 emulated PogoDrones on a 10 x 5 grid, 0.6 m apart: the description every config of its graph is
# generated from (format: tools/pogo/fleet/include/pogo/fleet/fleet.hpp). Every key is required.
#   pogo fleet generate deploy/fleets/grid_50.yaml --out grid_50.launch.yaml
#   pogo launch grid_50.launch.yaml &
#   pogo mission --vehicles all --fleet deploy/fleets/grid_50.yaml   (each vehicle hovers and bounces above its own spot)
# For the lab: radio.link crazyradio and mocap.server_address the Motive PC's (deploy/fleets/lab_4.yaml).
fleet: grid-50
vehicles:
  count: 50
  first_id: 1
  rigid_body_name: "cf{id}"     # Motive's rigid body names (streaming ids are the vehicle ids)
layout:
  columns: 10
  spacing_m: 0.6
  origin_m: [0.0, 0.0, 0.1]     # vehicle 1's spot; z: the emulated stand's height
  stand_offset_m: [0.0, -0.3]  # each vehicle's stand, from its spot: it starts and lands there
arena:
  margin_m: 0.5                 # the controller's goal box: the grid's spots and this much around them
  max_height_m: 2.5
radio:
  link: emulated                # udp:// to the emulator's ports
  address_base: E7E7E7E701      # (crazyradio only) vehicle i: this + i
  channel: 80
  rate: 2M
  first_device: 0
  vehicles_per_radio: 1
  emulators: 1
mocap:
  server_address: 127.0.0.1     # the emulator
