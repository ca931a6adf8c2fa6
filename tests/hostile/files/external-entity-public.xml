<?xml version="1.0"?>
<!DOCTYPE Transmittal PUBLIC "-//EVIL//x" "file:///etc/passwd">
<Transmittal format="sedris-light/1"/>
