<?xml version="1.0"?>
<!DOCTYPE a [<!ENTITY e "xx">]>
<fmiModelDescription fmiVersion="2.0" description="&e;&e;"/>
