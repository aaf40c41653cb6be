#pragma once
// ROS map_server files in and out: to be implemented (see spare issue). Declared here so
// every component shares one loader.
